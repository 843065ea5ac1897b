<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PneumaticMotor" guid="{b453c6a4-9d86-be9c-3cb8-485db8ba5432}" description="Actuation unit of seed 004: two proportional pressure valves (0-10 V -&gt; 0-6 bar, first- or second-order pressure response, zero-point suppression, optional hysteresis) feeding a reversible vane air motor (linear torque-speed line scaled by catalogue pressure correction factors, air consumption, rotor inertia), driving the output shaft through a harmonic drive (ratio, forward/back-driven efficiency, three-segment stiffness with damping). Force-element causality: inputs valve voltages and output-shaft angle and speed; output shaft torque." generationTool="exosim 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="PneumaticMotor" completedIntegratorStepNotNeeded="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true"/>
  <CoSimulation modelIdentifier="PneumaticMotor" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m/rad">
      <BaseUnit kg="1" m="2" s="-2" rad="-1"/>
    </Unit>
    <Unit name="N.m/s">
      <BaseUnit kg="1" m="2" s="-3"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
      <DisplayUnit name="GPa" factor="1e-9"/>
    </Unit>
    <Unit name="Pa/s">
      <BaseUnit kg="1" m="-1" s="-3"/>
      <DisplayUnit name="bar/s" factor="1e-5"/>
    </Unit>
    <Unit name="Pa/s2">
      <BaseUnit kg="1" m="-1" s="-4"/>
    </Unit>
    <Unit name="V">
      <BaseUnit kg="1" m="2" s="-3" A="-1"/>
    </Unit>
    <Unit name="V/s">
      <BaseUnit kg="1" m="2" s="-4" A="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="cm3" factor="1000000"/>
      <DisplayUnit name="L" factor="1000"/>
    </Unit>
    <Unit name="m3/rad">
      <BaseUnit m="3" rad="-1"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/min" factor="60000"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
      <DisplayUnit name="deg/s2" factor="57.29577951308232"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="PressureCorrection">
      <Enumeration>
        <Item name="Catalogue" value="1"/>
        <Item name="GaugeRatio" value="2"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Refused calls and failures (always logged, whatever loggingOn says)"/>
    <Category name="logStatusWarning" description="Warnings"/>
    <Category name="logStatusFatal" description="Fatal errors, e.g. a caught panic (always logged)"/>
    <Category name="logCalls" description="The name of every FMI function called"/>
    <Category name="logSolver" description="Internal integrator statistics of every co-simulation step"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="T_stall" valueReference="0" description="Motor stall torque at the reference pressure p_ref (default: 200 W at 5000 rpm, physics.md 2.1 illustrative set)" causality="parameter" variability="fixed">
      <Real unit="N.m" start="0.764" min="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="omega_free" valueReference="1" description="Motor free (no-load) speed at the reference pressure p_ref (default 10000 rpm)" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="rpm" start="1047.1975511965977" min="0.001"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="p_ref" valueReference="2" description="Gauge pressure at which T_stall, omega_free, Q_stall and Q_free are given (catalogue: 6.3 bar)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" start="630000" min="1000"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="correction" valueReference="3" description="Pressure correction factors: 1 = Atlas Copco table (interpolated; torque, speed and air proportional to p below 3 bar), 2 = torque p/p_ref, speed 1, air (p_atm + p)/(p_atm + p_ref)" causality="parameter" variability="fixed">
      <Enumeration declaredType="PressureCorrection" start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="Q_stall" valueReference="4" description="Air consumption (free air) at stall and p_ref (leakage; assumed 90 NL/min)" causality="parameter" variability="fixed">
      <Real unit="m3/s" displayUnit="L/min" start="0.0015" min="0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="Q_free" valueReference="5" description="Air consumption (free air) at free speed and p_ref (assumed 270 NL/min, about 30 % isothermal efficiency at maximum power)" causality="parameter" variability="fixed">
      <Real unit="m3/s" displayUnit="L/min" start="0.0045" min="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="J_rotor" valueReference="6" description="Rotor inertia incl. the wave generator, motor side (assumed; must be &gt; 0)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="2e-5" min="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="b_rotor" valueReference="7" description="Viscous loss on the rotor beyond the catalogue line (which is net of the motor&apos;s own friction)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="p_atm" valueReference="8" description="Atmospheric pressure (absolute); all other pressures are gauge" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" start="101325" min="1000"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="p_max" valueReference="9" description="Valve set pressure at 10 V (0-10 V gives 0-p_max, Festo VPPM 6-bar type)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" start="600000" min="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="u_zero" valueReference="10" description="Zero-point suppression: below this voltage the valve exhausts (set pressure 0)" causality="parameter" variability="fixed">
      <Real unit="V" start="0.1" min="0" max="10"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="hysteresis" valueReference="11" description="Width of the valve&apos;s hysteresis band (play operator on the voltage, rescaled so both branches meet at 0 and 10 V); 0 = none" causality="parameter" variability="fixed">
      <Real unit="V" start="0" min="0" max="5"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="tau_hyst" valueReference="12" description="Time constant with which the play state follows outside the hysteresis band" causality="parameter" variability="fixed">
      <Real unit="s" start="0.001" min="1e-6"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="valveOrder" valueReference="13" description="Pressure dynamics: 1 = first order (tau_valve), 2 = second order (f_valve, zeta_valve)" causality="parameter" variability="fixed">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="tau_valve" valueReference="14" description="Time constant of the first-order pressure response (no catalogue value: 10-100 ms by downstream volume)" causality="parameter" variability="fixed">
      <Real unit="s" start="0.03" min="1e-6"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="f_valve" valueReference="15" description="Natural frequency of the second-order pressure response" causality="parameter" variability="fixed">
      <Real unit="Hz" start="5" min="0.001"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="zeta_valve" valueReference="16" description="Damping ratio of the second-order pressure response" causality="parameter" variability="fixed">
      <Real unit="1" start="1" min="0.001"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="N" valueReference="17" description="Harmonic-drive ratio (wave generator to output), z_F/(z_C - z_F)" causality="parameter" variability="fixed">
      <Real unit="1" start="100" min="1"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="reverseDirection" valueReference="18" description="Output turns opposite to the motor (circular spline fixed, flexspline output)" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="eta_forward" valueReference="19" description="Gear efficiency for forward power flow (motor drives), in (0, 1]" causality="parameter" variability="fixed">
      <Real unit="1" start="0.8" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="eta_back" valueReference="20" description="Gear efficiency when back-driven (load drives the motor), in (0, 1]" causality="parameter" variability="fixed">
      <Real unit="1" start="0.7" min="0" max="1"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="omega_eps" valueReference="21" description="Output-side gear speed against the torque over which the efficiency switches smoothly from forward to back-driven (stall counts as forward)" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="0.05" min="1e-9"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="T1" valueReference="22" description="Torque at the end of the K1 segment (HFUC-32-100 catalogue)" causality="parameter" variability="fixed">
      <Real unit="N.m" start="29" min="1e-6"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="T2" valueReference="23" description="Torque at the end of the K2 segment (&gt; T1)" causality="parameter" variability="fixed">
      <Real unit="N.m" start="108" min="1e-6"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="K1" valueReference="24" description="Torsional stiffness for |tau| &lt; T1 (output side)" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="67000" min="1"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="K2" valueReference="25" description="Torsional stiffness for T1 &lt; |tau| &lt; T2" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="110000" min="1"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="K3" valueReference="26" description="Torsional stiffness for |tau| &gt; T2" causality="parameter" variability="fixed">
      <Real unit="N.m/rad" start="120000" min="1"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="kinkSmoothing" valueReference="27" description="Half-width of the rounding at each stiffness kink, as a fraction of the shorter of the first two twist segments" causality="parameter" variability="fixed">
      <Real unit="1" start="0.05" min="0" max="0.5"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="c_twist" valueReference="28" description="Torsional damping of the flexspline (assumed: damping ratio about 0.05 at the defaults)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="12" min="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="k_correction" valueReference="29" description="Rate pulling the twist toward s theta_m/N - theta_out (0 = off: twist from the speeds, as held inputs need)" causality="parameter" variability="fixed">
      <Real unit="1/s" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="displacement" valueReference="30" description="Volume the vanes sweep per radian (default T_stall/p_ref of the default motor: an ideal motor&apos;s stall torque per pressure); used with hold" causality="parameter" variability="fixed">
      <Real unit="m3/rad" start="1.2127e-6" min="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="V_port" valueReference="31" description="Air volume trapped per port (motor chamber and hose to the blocked valve) when hold is on (assumed 20 cm3)" causality="parameter" variability="fixed">
      <Real unit="m3" displayUnit="cm3" start="2e-5" min="1e-9"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="f_sensor" valueReference="32" description="Bandwidth of the torque feedback tau_FB (first-order sensor and filter; assumed: 10 Hz keeps a torque loop clear of the 92 Hz flexspline mode)" causality="parameter" variability="fixed">
      <Real unit="Hz" start="10" min="0.001"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="p_A_start" valueReference="33" description="Initial pressure at port A" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="p_B_start" valueReference="34" description="Initial pressure at port B" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" start="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="phi_start" valueReference="35" description="Initial flexspline twist; the rotor starts at s N (theta_out + phi_start)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="u_A" valueReference="36" description="Voltage of valve A (port A: drives the motor forward)" causality="input" variability="continuous">
      <Real unit="V" start="0" min="0" max="10"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="u_B" valueReference="37" description="Voltage of valve B (port B: drives the motor backward; both ports equally pressurised: no torque at rest, only a damper when moved; with hold they lock)" causality="input" variability="continuous">
      <Real unit="V" start="0" min="0" max="10"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="hold" valueReference="38" description="Both ports shut off from their valves: the air is trapped and compressed or expanded isothermally by the vanes, so the motor holds against a load like an ideal, leak-free air spring (seed 004 holds the trunk by stopping the discharge); no air is consumed. A discrete input: Model Exchange hosts change it in event mode" causality="input" variability="discrete">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="theta_out" valueReference="39" description="Output-shaft angle from the body (sets the initial twist; used further only with k_correction)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="omega_out" valueReference="40" description="Output-shaft speed from the body (must be der(theta_out))" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="p_A" valueReference="41" description="Pressure at motor port A (valve A output, gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="p_B" valueReference="42" description="Pressure at motor port B (valve B output, gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="100000"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="r_A" valueReference="43" description="Rate of p_A (second-order valve)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" nominal="1000000"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="r_B" valueReference="44" description="Rate of p_B (second-order valve)" causality="local" variability="continuous" initial="calculated">
      <Real unit="Pa/s" nominal="1000000"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="uh_A" valueReference="45" description="Voltage after the hysteresis play of valve A" causality="local" variability="continuous" initial="calculated">
      <Real unit="V" nominal="1"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="uh_B" valueReference="46" description="Voltage after the hysteresis play of valve B" causality="local" variability="continuous" initial="calculated">
      <Real unit="V" nominal="1"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="theta_m" valueReference="47" description="Rotor (wave generator) angle" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" nominal="100"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="omega_m" valueReference="48" description="Motor (rotor) speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm" nominal="100"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="phi" valueReference="49" description="Flexspline twist s theta_m/N - theta_out, output side" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg" nominal="0.001"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="tau_FB" valueReference="50" description="Torque feedback: tau through the first-order torque sensor of bandwidth f_sensor (starts at tau)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m" nominal="10"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="tau" valueReference="51" description="Torque on the output shaft, positive along theta_out: K(phi) + c der(phi)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="tau_m" valueReference="52" description="Air-motor torque on the rotor: torque-speed line of port A minus that of port B, each saturating beyond -1 and 2 free speeds" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="Q_air" valueReference="53" description="Air consumption of both ports, free air (NL/min at atmospheric pressure): f_Q(p) Q_stall at stall up to f_Q(p) Q_free at and beyond free speed, per port" causality="output" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="P_mech" valueReference="54" description="Mechanical power delivered to the output shaft, tau omega_out" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="P_pn" valueReference="55" description="Pneumatic power in: isothermal power of the consumed air, p_atm Q ln(1 + p/p_atm) per port" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="der(p_A)" valueReference="56" description="time derivative of p_A" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="42"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="der(p_B)" valueReference="57" description="time derivative of p_B" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="43"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="der(r_A)" valueReference="58" description="time derivative of r_A" causality="local" variability="continuous">
      <Real unit="Pa/s2" derivative="44"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="der(r_B)" valueReference="59" description="time derivative of r_B" causality="local" variability="continuous">
      <Real unit="Pa/s2" derivative="45"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="der(uh_A)" valueReference="60" description="time derivative of uh_A" causality="local" variability="continuous">
      <Real unit="V/s" derivative="46"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="der(uh_B)" valueReference="61" description="time derivative of uh_B" causality="local" variability="continuous">
      <Real unit="V/s" derivative="47"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="der(theta_m)" valueReference="62" description="time derivative of theta_m" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="48"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="der(omega_m)" valueReference="63" description="time derivative of omega_m" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="49"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="der(phi)" valueReference="64" description="time derivative of phi" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="50"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="der(tau_FB)" valueReference="65" description="time derivative of tau_FB" causality="local" variability="continuous">
      <Real unit="N.m/s" derivative="51"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="solver.relativeTolerance" valueReference="66" description="Relative tolerance of the internal integrator (Co-Simulation only); a tighter tolerance from fmi2SetupExperiment takes precedence" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="1e-12" max="0.01"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="42" dependencies="42" dependenciesKind="dependent"/>
      <Unknown index="43" dependencies="43" dependenciesKind="dependent"/>
      <Unknown index="49" dependencies="49" dependenciesKind="dependent"/>
      <Unknown index="50" dependencies="50" dependenciesKind="dependent"/>
      <Unknown index="51" dependencies="51" dependenciesKind="dependent"/>
      <Unknown index="52" dependencies="40 41 48 49 50" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="42 43 49" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="54" dependencies="39 42 43 49" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="40 41 48 49 50" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="39 42 43 49" dependenciesKind="dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="57" dependencies="37 39 42 44 46 49" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="38 39 43 45 49" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="37 39 42 44 46" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="39 43 45 47" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="37 46" dependenciesKind="dependent dependent"/>
      <Unknown index="62" dependencies="38 47" dependenciesKind="dependent dependent"/>
      <Unknown index="63" dependencies="49" dependenciesKind="dependent"/>
      <Unknown index="64" dependencies="40 41 42 43 48 49 50" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="40 41 48 49 50" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="40 41 48 49 50 51" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 39 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 39 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 39 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 38 39 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 38 39" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="61" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="62" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="64" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="65" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 40 41" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="66" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
