<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HydraulicCylinder" guid="{27db9115-0ef9-fee2-39cc-2e9a37b38bfe}" description="Double-acting hydraulic cylinder with compressible oil (entrained air), a critically lapped 4/3 proportional valve with spool dynamics, laminar leakage, Stribeck/Coulomb/viscous seal friction and push-only end stops. Force-element causality: inputs valve command, rod position and velocity; output rod force." generationTool="exosim 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="HydraulicCylinder" completedIntegratorStepNotNeeded="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true"/>
  <CoSimulation modelIdentifier="HydraulicCylinder" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s2">
      <BaseUnit s="-2"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/mm" factor="0.001"/>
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
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="m2/s">
      <BaseUnit m="2" s="-1"/>
      <DisplayUnit name="cSt" factor="1000000"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="cm3" factor="1000000"/>
      <DisplayUnit name="L" factor="1000"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/min" factor="60000"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="ValveSizing">
      <Enumeration>
        <Item name="RatedFlow" value="1"/>
        <Item name="OrificeArea" value="2"/>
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
    <ScalarVariable name="D_bore" valueReference="0" description="Piston (bore) diameter" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.025" min="0.0001"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="d_rod" valueReference="1" description="Rod diameter (must be smaller than D_bore)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.012" min="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="stroke" valueReference="2" description="Stroke; x = 0 fully retracted" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.05" min="0.0001"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="V_A0" valueReference="3" description="Dead volume of chamber A (cap side) incl. line to the valve" causality="parameter" variability="fixed">
      <Real unit="m3" displayUnit="cm3" start="2e-6" min="1e-12"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="V_B0" valueReference="4" description="Dead volume of chamber B (rod side) incl. line to the valve" causality="parameter" variability="fixed">
      <Real unit="m3" displayUnit="cm3" start="2e-6" min="1e-12"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="beta_L" valueReference="5" description="Bulk modulus of the air-free oil" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="GPa" start="1600000000" min="1000000"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="airFraction" valueReference="6" description="Volume fraction of entrained air at atmospheric pressure (0 allowed)" causality="parameter" variability="fixed">
      <Real unit="1" start="0.005" min="0" max="0.5"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="polytropicIndex" valueReference="7" description="Polytropic index of the entrained air (1 isothermal, 1.4 adiabatic)" causality="parameter" variability="fixed">
      <Real unit="1" start="1" min="1" max="1.4"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="p_atm" valueReference="8" description="Atmospheric pressure (absolute); all other pressures are gauge" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" start="101325" min="1000"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="p_vapour" valueReference="9" description="Vapour pressure of the oil (absolute): chamber pressures never fall below it" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" start="2000" min="1"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="rho" valueReference="10" description="Oil density (HLP46)" causality="parameter" variability="fixed">
      <Real unit="kg/m3" start="870" min="100"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="nu" valueReference="11" description="Kinematic viscosity of the oil (ISO VG 46 at 40 C); sets p_cr with Re_cr" causality="parameter" variability="fixed">
      <Real unit="m2/s" displayUnit="cSt" start="4.6e-5" min="1e-7"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="valveSizing" valueReference="12" description="Valve flow law: 1 = rated flow Q_N at dp_N per land, 2 = Cd, area gradient and spool stroke" causality="parameter" variability="fixed">
      <Enumeration declaredType="ValveSizing" start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="Q_N" valueReference="13" description="Rated flow of one land at full opening and pressure drop dp_N (valveSizing = 1)" causality="parameter" variability="fixed">
      <Real unit="m3/s" displayUnit="L/min" start="0.00016666666666666666" min="1e-9"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="dp_N" valueReference="14" description="Pressure drop per land at which Q_N is rated (valveSizing = 1)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" start="3500000" min="1"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="Cd" valueReference="15" description="Discharge coefficient of the valve orifices" causality="parameter" variability="fixed">
      <Real unit="1" start="0.61" min="0.01" max="1"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="areaGradient" valueReference="16" description="Orifice area per spool displacement, w (valveSizing = 2)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.004" min="1e-6"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="x_v_max" valueReference="17" description="Spool displacement at full opening (valveSizing = 2)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" start="0.00025" min="1e-7"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="Re_cr" valueReference="18" description="Critical Reynolds number: p_cr = rho/2 (Re_cr nu/(Cd D_H))^2 at full opening" causality="parameter" variability="fixed">
      <Real unit="1" start="150" min="1"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="valveOrder" valueReference="19" description="Spool dynamics: 1 = first order (time constant 1/(2 pi f_valve)), 2 = second order" causality="parameter" variability="fixed">
      <Integer start="2" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="f_valve" valueReference="20" description="Bandwidth of the spool dynamics" causality="parameter" variability="fixed">
      <Real unit="Hz" start="10" min="0.001"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="zeta_valve" valueReference="21" description="Damping ratio of the second-order spool dynamics" causality="parameter" variability="fixed">
      <Real unit="1" start="1" min="0.001"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="p_supply" valueReference="22" description="Supply pressure (used unless useSupplyInput)" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" start="10000000"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="p_tank" valueReference="23" description="Tank (return) pressure" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="useSupplyInput" valueReference="24" description="Take the supply pressure from the input p_S instead of p_supply" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="C_Li" valueReference="25" description="Internal (A to B, across the piston) laminar leakage conductance" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="1e-13" min="0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="C_Le" valueReference="26" description="External (chamber to environment) laminar leakage conductance, each chamber" causality="parameter" variability="fixed">
      <Real unit="m3/(s.Pa)" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="F_brk" valueReference="27" description="Breakaway friction force (&gt;= F_C)" causality="parameter" variability="fixed">
      <Real unit="N" start="25" min="0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="F_C" valueReference="28" description="Coulomb friction force" causality="parameter" variability="fixed">
      <Real unit="N" start="20" min="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="v_brk" valueReference="29" description="Breakaway friction velocity (Stribeck v_St = sqrt(2) v_brk, Coulomb v_brk/10)" causality="parameter" variability="fixed">
      <Real unit="m/s" start="0.1" min="1e-6"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="f_visc" valueReference="30" description="Viscous friction coefficient" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="100" min="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="k_stop" valueReference="31" description="Stiffness of the end stops at x = 0 and x = stroke" causality="parameter" variability="fixed">
      <Real unit="N/m" start="100000000" min="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="d_stop" valueReference="32" description="Damping of the end stops, limited by the spring force (continuous at contact, only pushes)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" start="100000" min="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="p_A_start" valueReference="33" description="Initial pressure in chamber A" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" start="1000000"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="p_B_start" valueReference="34" description="Initial pressure in chamber B" causality="parameter" variability="fixed">
      <Real unit="Pa" displayUnit="bar" start="1000000"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="u" valueReference="35" description="Valve command, normalised: +1 opens P to A and B to T fully" causality="input" variability="continuous">
      <Real unit="1" start="0" min="-1" max="1"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="x" valueReference="36" description="Rod position from the body (0 = fully retracted)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.025"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="v" valueReference="37" description="Rod velocity from the body (must be der(x))" causality="input" variability="continuous">
      <Real unit="m/s" start="0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="p_S" valueReference="38" description="Supply pressure (used when useSupplyInput)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="10000000"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="F" valueReference="39" description="Force on the rod, positive extending: p_A A_A - p_B A_B - friction + end stops" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="p_A" valueReference="40" description="Pressure in chamber A (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="10000000"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="p_B" valueReference="41" description="Pressure in chamber B (gauge)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar" nominal="10000000"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="Q_A" valueReference="42" description="Valve flow into chamber A" causality="output" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="Q_B" valueReference="43" description="Valve flow out of chamber B" causality="output" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="x_v" valueReference="44" description="Spool position, normalised to [-1, 1]" causality="output" variability="continuous" initial="calculated">
      <Real unit="1" nominal="1"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="P_hyd" valueReference="45" description="Hydraulic power into the cylinder ports, p_A Q_A - p_B Q_B" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="k_h" valueReference="46" description="Hydraulic stiffness beta_A A_A^2/V_A + beta_B A_B^2/V_B of the oil columns" causality="output" variability="continuous">
      <Real unit="N/m" displayUnit="N/mm"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="v_v" valueReference="47" description="Spool velocity (second-order valve)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1/s" nominal="10"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="der(p_A)" valueReference="48" description="time derivative of p_A" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="41"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="der(p_B)" valueReference="49" description="time derivative of p_B" causality="local" variability="continuous">
      <Real unit="Pa/s" derivative="42"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="der(x_v)" valueReference="50" description="time derivative of x_v" causality="local" variability="continuous">
      <Real unit="1/s" derivative="45"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="der(v_v)" valueReference="51" description="time derivative of v_v" causality="local" variability="continuous">
      <Real unit="1/s2" derivative="48"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="solver.relativeTolerance" valueReference="52" description="Relative tolerance of the internal integrator (Co-Simulation only); a tighter tolerance from fmi2SetupExperiment takes precedence" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="1e-12" max="0.01"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="40" dependencies="37 38 41 42" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="41" dependenciesKind="dependent"/>
      <Unknown index="42" dependencies="42" dependenciesKind="dependent"/>
      <Unknown index="43" dependencies="39 41 45" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="44" dependencies="39 42 45" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="45" dependencies="45" dependenciesKind="dependent"/>
      <Unknown index="46" dependencies="39 41 42 45" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="37 41 42" dependenciesKind="dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="49" dependencies="37 38 39 41 42 45" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="37 38 39 41 42 45" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="36 45 48" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="52" dependencies="36 45 48" dependenciesKind="dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
