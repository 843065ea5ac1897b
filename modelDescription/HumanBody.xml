<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HumanBody" guid="{59211ad6-fb4b-574c-5069-be8288355151}" description="Sagittal-plane human body: shank, thigh and HAT (head, arms, trunk) on fixed feet, with ankle, knee and hip joints each driven by a motion law (inverse dynamics: the torques the motion needs) or free (forward dynamics from actuator torques). Segment values from body mass, height and sex (de Leva 1996, Winter/Dempster or slender rods), optional exoskeleton link masses, three linear actuators with attachment points scaled with height." generationTool="exosim 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="HumanBody" completedIntegratorStepNotNeeded="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true"/>
  <CoSimulation modelIdentifier="HumanBody" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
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
    <SimpleType name="JointMode">
      <Enumeration>
        <Item name="Driven" value="1"/>
        <Item name="Free" value="2"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="MotionLaw">
      <Enumeration>
        <Item name="None" value="1"/>
        <Item name="Constant" value="2"/>
        <Item name="Cycloidal" value="3"/>
        <Item name="Harmonic" value="4"/>
        <Item name="Input" value="5"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SegmentTable">
      <Enumeration>
        <Item name="DeLeva" value="1"/>
        <Item name="WinterDempster" value="2"/>
        <Item name="SlenderRod" value="3"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Sex">
      <Enumeration>
        <Item name="Male" value="1"/>
        <Item name="Female" value="2"/>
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
  <DefaultExperiment startTime="0" stopTime="7" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="bodyMass" valueReference="0" description="Body mass of the wearer (must be &gt; 0)" causality="parameter" variability="fixed">
      <Real unit="kg" start="80" min="0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="height" valueReference="1" description="Body height of the wearer (must be &gt; 0); segment lengths and actuator attachments scale with it" causality="parameter" variability="fixed">
      <Real unit="m" start="1.75" min="0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="sex" valueReference="2" description="Sex for the de Leva table: 1 = Male, 2 = Female (Winter and slender rods are unisex)" causality="parameter" variability="fixed">
      <Enumeration declaredType="Sex" start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="segmentTable" valueReference="3" description="Segment table: 1 = de Leva 1996, 2 = Winter/Dempster, 3 = uniform slender rods (I = m L^2/12, seed 000)" causality="parameter" variability="fixed">
      <Enumeration declaredType="SegmentTable" start="1" min="1" max="3"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="legCount" valueReference="4" description="Number of legs the shank and thigh segments stand for (2: both legs move together; torques are totals)" causality="parameter" variability="fixed">
      <Integer start="2" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="g" valueReference="5" description="Gravitational acceleration" causality="parameter" variability="fixed">
      <Real unit="m/s2" start="9.81" min="0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="shank.m_given" valueReference="6" description="Mass of one shank given by the user (0: from the table)" causality="parameter" variability="fixed">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="shank.L_given" valueReference="7" description="Length of the shank given by the user (0: from the table)" causality="parameter" variability="fixed">
      <Real unit="m" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="shank.c_given" valueReference="8" description="COM distance of the shank from the knee given by the user (0: from the table)" causality="parameter" variability="fixed">
      <Real unit="m" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="shank.I_given" valueReference="9" description="Inertia of one shank about its COM (sagittal flexion) given by the user (0: from the table; scaled with a given mass otherwise)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="shank.m_exo" valueReference="10" description="Extra mass fixed to one shank (exoskeleton link)" causality="parameter" variability="fixed">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="shank.c_exo" valueReference="11" description="COM of the extra mass: distance from the knee along the shank (towards the ankle)" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="shank.I_exo" valueReference="12" description="Inertia of the extra mass about its own COM" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="shank.m" valueReference="13" description="Mass of one shank (table or given; without extra mass)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="shank.L" valueReference="14" description="Length of the shank (knee to ankle)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="shank.c" valueReference="15" description="COM distance of the shank from the knee" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="shank.I" valueReference="16" description="Inertia of one shank about its COM for sagittal flexion (without extra mass)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="thigh.m_given" valueReference="17" description="Mass of one thigh given by the user (0: from the table)" causality="parameter" variability="fixed">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="thigh.L_given" valueReference="18" description="Length of the thigh given by the user (0: from the table)" causality="parameter" variability="fixed">
      <Real unit="m" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="thigh.c_given" valueReference="19" description="COM distance of the thigh from the hip given by the user (0: from the table)" causality="parameter" variability="fixed">
      <Real unit="m" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="thigh.I_given" valueReference="20" description="Inertia of one thigh about its COM (sagittal flexion) given by the user (0: from the table; scaled with a given mass otherwise)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="thigh.m_exo" valueReference="21" description="Extra mass fixed to one thigh (exoskeleton link)" causality="parameter" variability="fixed">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="thigh.c_exo" valueReference="22" description="COM of the extra mass: distance from the hip along the thigh (towards the knee)" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="thigh.I_exo" valueReference="23" description="Inertia of the extra mass about its own COM" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="thigh.m" valueReference="24" description="Mass of one thigh (table or given; without extra mass)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="thigh.L" valueReference="25" description="Length of the thigh (hip to knee)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="thigh.c" valueReference="26" description="COM distance of the thigh from the hip" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="thigh.I" valueReference="27" description="Inertia of one thigh about its COM for sagittal flexion (without extra mass)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="HAT.m_given" valueReference="28" description="Mass of HAT given by the user (0: from the table)" causality="parameter" variability="fixed">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="HAT.L_given" valueReference="29" description="Length of the HAT given by the user (0: from the table)" causality="parameter" variability="fixed">
      <Real unit="m" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="HAT.c_given" valueReference="30" description="COM distance of the HAT from the hip given by the user (0: from the table)" causality="parameter" variability="fixed">
      <Real unit="m" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="HAT.I_given" valueReference="31" description="Inertia of HAT about its COM (sagittal flexion) given by the user (0: from the table; scaled with a given mass otherwise)" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="HAT.m_exo" valueReference="32" description="Extra mass fixed to HAT (exoskeleton link)" causality="parameter" variability="fixed">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="HAT.c_exo" valueReference="33" description="COM of the extra mass: distance from the hip along the HAT (towards the head)" causality="parameter" variability="fixed">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="HAT.I_exo" valueReference="34" description="Inertia of the extra mass about its own COM" causality="parameter" variability="fixed">
      <Real unit="kg.m2" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="HAT.m" valueReference="35" description="Mass of HAT (table or given; without extra mass)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="HAT.L" valueReference="36" description="Length of the HAT (hip to vertex)" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="HAT.c" valueReference="37" description="COM distance of the HAT from the hip" causality="calculatedParameter" variability="fixed">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="HAT.I" valueReference="38" description="Inertia of HAT about its COM for sagittal flexion (without extra mass)" causality="calculatedParameter" variability="fixed">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="ankle.mode" valueReference="39" description="1 = Driven (angle follows ankle.law), 2 = Free (angle results from the torques)" causality="parameter" variability="fixed">
      <Enumeration declaredType="JointMode" start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="ankle.law" valueReference="40" description="Motion law of a driven joint: 1 = None, 2 = Constant q0, 3 = Cycloidal rise-hold-return, 4 = Harmonic amplitude*sin(omega t) + q0, 5 = Input (ankle.q_in, w_in, a_in)" causality="parameter" variability="fixed">
      <Enumeration declaredType="MotionLaw" start="2" min="1" max="5"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="ankle.q0" valueReference="41" description="Constant angle, start of the cycloid, offset of the harmonic law; initial angle when free (positive: dorsiflexion (shank forward of vertical))" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="ankle.amplitude" valueReference="42" description="Amplitude of the cycloidal or harmonic law" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="ankle.omega" valueReference="43" description="Angular frequency of the harmonic law" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="1"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="ankle.tRise" valueReference="44" description="Cycloidal law: duration of the rise from q0 to q0 + amplitude, starting at t = 0" causality="parameter" variability="fixed">
      <Real unit="s" start="3" min="1e-6"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="ankle.tHold" valueReference="45" description="Cycloidal law: duration of the hold at q0 + amplitude" causality="parameter" variability="fixed">
      <Real unit="s" start="1" min="0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="ankle.tReturn" valueReference="46" description="Cycloidal law: duration of the return to q0" causality="parameter" variability="fixed">
      <Real unit="s" start="3" min="1e-6"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="ankle.damping" valueReference="47" description="Passive viscous damping of the ankle (torque -damping*w)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="ankle.tau_in" valueReference="48" description="Torque of a rotary actuator at the ankle (positive: dorsiflexion (shank forward of vertical))" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="ankle.tau_in2" valueReference="49" description="Torque of a second rotary actuator at the ankle (e.g. the other leg&apos;s unit), added to ankle.tau_in" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="ankle.q_in" valueReference="50" description="Angle of the ankle when ankle.law = Input" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="ankle.w_in" valueReference="51" description="Angular speed of the ankle when ankle.law = Input (must be der(q_in))" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="ankle.a_in" valueReference="52" description="Angular acceleration of the ankle when ankle.law = Input (must be der(w_in))" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="ankle.q" valueReference="53" description="Angle of the ankle (positive: dorsiflexion (shank forward of vertical))" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="ankle.w" valueReference="54" description="Angular speed of the ankle" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="ankle.a" valueReference="55" description="Angular acceleration of the ankle" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="ankle.tau" valueReference="56" description="Total torque the ankle needs for the motion: M(q) a + C(q, w) + G(q) + damping*w (generalized force of ankle.q)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="ankle.tau_act" valueReference="57" description="Torque supplied by the actuators at the ankle: ankle.tau_in + ankle.tau_in2 + linear actuator force x moment arm" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="ankle.tau_muscle" valueReference="58" description="Muscle torque the wearer still supplies at the ankle: tau - tau_act (0 when free)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="ankle.P" valueReference="59" description="Joint power tau*w" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="knee.mode" valueReference="60" description="1 = Driven (angle follows knee.law), 2 = Free (angle results from the torques)" causality="parameter" variability="fixed">
      <Enumeration declaredType="JointMode" start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="knee.law" valueReference="61" description="Motion law of a driven joint: 1 = None, 2 = Constant q0, 3 = Cycloidal rise-hold-return, 4 = Harmonic amplitude*sin(omega t) + q0, 5 = Input (knee.q_in, w_in, a_in)" causality="parameter" variability="fixed">
      <Enumeration declaredType="MotionLaw" start="2" min="1" max="5"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="knee.q0" valueReference="62" description="Constant angle, start of the cycloid, offset of the harmonic law; initial angle when free (positive: flexion)" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="knee.amplitude" valueReference="63" description="Amplitude of the cycloidal or harmonic law" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="knee.omega" valueReference="64" description="Angular frequency of the harmonic law" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="1"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="knee.tRise" valueReference="65" description="Cycloidal law: duration of the rise from q0 to q0 + amplitude, starting at t = 0" causality="parameter" variability="fixed">
      <Real unit="s" start="3" min="1e-6"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="knee.tHold" valueReference="66" description="Cycloidal law: duration of the hold at q0 + amplitude" causality="parameter" variability="fixed">
      <Real unit="s" start="1" min="0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="knee.tReturn" valueReference="67" description="Cycloidal law: duration of the return to q0" causality="parameter" variability="fixed">
      <Real unit="s" start="3" min="1e-6"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="knee.damping" valueReference="68" description="Passive viscous damping of the knee (torque -damping*w)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="knee.tau_in" valueReference="69" description="Torque of a rotary actuator at the knee (positive: flexion)" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="knee.tau_in2" valueReference="70" description="Torque of a second rotary actuator at the knee (e.g. the other leg&apos;s unit), added to knee.tau_in" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="knee.q_in" valueReference="71" description="Angle of the knee when knee.law = Input" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="knee.w_in" valueReference="72" description="Angular speed of the knee when knee.law = Input (must be der(q_in))" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="knee.a_in" valueReference="73" description="Angular acceleration of the knee when knee.law = Input (must be der(w_in))" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="knee.q" valueReference="74" description="Angle of the knee (positive: flexion)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="knee.w" valueReference="75" description="Angular speed of the knee" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="knee.a" valueReference="76" description="Angular acceleration of the knee" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="knee.tau" valueReference="77" description="Total torque the knee needs for the motion: M(q) a + C(q, w) + G(q) + damping*w (generalized force of knee.q)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="knee.tau_act" valueReference="78" description="Torque supplied by the actuators at the knee: knee.tau_in + knee.tau_in2 + linear actuator force x moment arm" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="knee.tau_muscle" valueReference="79" description="Muscle torque the wearer still supplies at the knee: tau - tau_act (0 when free)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="knee.P" valueReference="80" description="Joint power tau*w" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="hip.mode" valueReference="81" description="1 = Driven (angle follows hip.law), 2 = Free (angle results from the torques)" causality="parameter" variability="fixed">
      <Enumeration declaredType="JointMode" start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="hip.law" valueReference="82" description="Motion law of a driven joint: 1 = None, 2 = Constant q0, 3 = Cycloidal rise-hold-return, 4 = Harmonic amplitude*sin(omega t) + q0, 5 = Input (hip.q_in, w_in, a_in)" causality="parameter" variability="fixed">
      <Enumeration declaredType="MotionLaw" start="3" min="1" max="5"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="hip.q0" valueReference="83" description="Constant angle, start of the cycloid, offset of the harmonic law; initial angle when free (positive: flexion (trunk forward))" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="hip.amplitude" valueReference="84" description="Amplitude of the cycloidal or harmonic law" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="deg" start="1.2217304763960306"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="hip.omega" valueReference="85" description="Angular frequency of the harmonic law" causality="parameter" variability="fixed">
      <Real unit="rad/s" start="1"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="hip.tRise" valueReference="86" description="Cycloidal law: duration of the rise from q0 to q0 + amplitude, starting at t = 0" causality="parameter" variability="fixed">
      <Real unit="s" start="3" min="1e-6"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="hip.tHold" valueReference="87" description="Cycloidal law: duration of the hold at q0 + amplitude" causality="parameter" variability="fixed">
      <Real unit="s" start="1" min="0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="hip.tReturn" valueReference="88" description="Cycloidal law: duration of the return to q0" causality="parameter" variability="fixed">
      <Real unit="s" start="3" min="1e-6"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="hip.damping" valueReference="89" description="Passive viscous damping of the hip (torque -damping*w)" causality="parameter" variability="fixed">
      <Real unit="N.m.s/rad" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="hip.tau_in" valueReference="90" description="Torque of a rotary actuator at the hip (positive: flexion (trunk forward))" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="hip.tau_in2" valueReference="91" description="Torque of a second rotary actuator at the hip (e.g. the other leg&apos;s unit), added to hip.tau_in" causality="input" variability="continuous">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="hip.q_in" valueReference="92" description="Angle of the hip when hip.law = Input" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="hip.w_in" valueReference="93" description="Angular speed of the hip when hip.law = Input (must be der(q_in))" causality="input" variability="continuous">
      <Real unit="rad/s" start="0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="hip.a_in" valueReference="94" description="Angular acceleration of the hip when hip.law = Input (must be der(w_in))" causality="input" variability="continuous">
      <Real unit="rad/s2" start="0"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="hip.q" valueReference="95" description="Angle of the hip (positive: flexion (trunk forward))" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="hip.w" valueReference="96" description="Angular speed of the hip" causality="output" variability="continuous">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="hip.a" valueReference="97" description="Angular acceleration of the hip" causality="output" variability="continuous">
      <Real unit="rad/s2"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="hip.tau" valueReference="98" description="Total torque the hip needs for the motion: M(q) a + C(q, w) + G(q) + damping*w (generalized force of hip.q)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="hip.tau_act" valueReference="99" description="Torque supplied by the actuators at the hip: hip.tau_in + hip.tau_in2 + linear actuator force x moment arm" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="hip.tau_muscle" valueReference="100" description="Muscle torque the wearer still supplies at the hip: tau - tau_act (0 when free)" causality="output" variability="continuous">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="hip.P" valueReference="101" description="Joint power tau*w" causality="output" variability="continuous">
      <Real unit="W"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="ankle.q_free" valueReference="102" description="State: angle of the ankle when free (held at q0 while driven)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="ankle.w_free" valueReference="103" description="State: angular speed of the ankle when free (0 while driven)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="knee.q_free" valueReference="104" description="State: angle of the knee when free (held at q0 while driven)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="knee.w_free" valueReference="105" description="State: angular speed of the knee when free (0 while driven)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="hip.q_free" valueReference="106" description="State: angle of the hip when free (held at q0 while driven)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="hip.w_free" valueReference="107" description="State: angular speed of the hip when free (0 while driven)" causality="local" variability="continuous" initial="calculated">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="scaleAttachments" valueReference="108" description="Attachment coordinates are given for a 1.75 m body and scaled by height/1.75 (false: used as given)" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="hipAct.upper_x" valueReference="109" description="Attachment on the HAT: forward coordinate from the hip in the HAT frame" causality="parameter" variability="fixed">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="hipAct.upper_y" valueReference="110" description="Attachment on the HAT: coordinate from the hip along the HAT (upwards)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.15"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="hipAct.lower_x" valueReference="111" description="Attachment on the thigh: forward coordinate from the hip in the thigh frame" causality="parameter" variability="fixed">
      <Real unit="m" start="0.08"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="hipAct.lower_y" valueReference="112" description="Attachment on the thigh: coordinate from the hip along the thigh (upwards)" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.25"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="hipAct.F" valueReference="113" description="Force of the hip actuator, positive pushing the attachments apart (with actuators on both legs: their sum)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="hipAct.length" valueReference="114" description="Distance between the attachment points of the hip actuator" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="hipAct.rate" valueReference="115" description="Rate of change of the hip actuator length" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="hipAct.arm" valueReference="116" description="Moment arm d(length)/d(hip.q): hip torque = F*arm" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="kneeAct.upper_x" valueReference="117" description="Attachment on the thigh: forward coordinate from the knee in the thigh frame" causality="parameter" variability="fixed">
      <Real unit="m" start="0.07"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="kneeAct.upper_y" valueReference="118" description="Attachment on the thigh: coordinate from the knee along the thigh (upwards)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.2"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="kneeAct.lower_x" valueReference="119" description="Attachment on the shank: forward coordinate from the knee in the shank frame" causality="parameter" variability="fixed">
      <Real unit="m" start="0.05"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="kneeAct.lower_y" valueReference="120" description="Attachment on the shank: coordinate from the knee along the shank (upwards)" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.1"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="kneeAct.F" valueReference="121" description="Force of the knee actuator, positive pushing the attachments apart (with actuators on both legs: their sum)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="kneeAct.length" valueReference="122" description="Distance between the attachment points of the knee actuator" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="kneeAct.rate" valueReference="123" description="Rate of change of the knee actuator length" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="kneeAct.arm" valueReference="124" description="Moment arm d(length)/d(knee.q): knee torque = F*arm" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="ankleAct.upper_x" valueReference="125" description="Attachment on the shank: forward coordinate from the ankle in the shank frame" causality="parameter" variability="fixed">
      <Real unit="m" start="0.06"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="ankleAct.upper_y" valueReference="126" description="Attachment on the shank: coordinate from the ankle along the shank (upwards)" causality="parameter" variability="fixed">
      <Real unit="m" start="0.25"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="ankleAct.lower_x" valueReference="127" description="Attachment on the foot (ground): forward coordinate from the ankle in the foot (ground) frame" causality="parameter" variability="fixed">
      <Real unit="m" start="0.12"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="ankleAct.lower_y" valueReference="128" description="Attachment on the foot (ground): coordinate from the ankle along the foot (ground) (upwards)" causality="parameter" variability="fixed">
      <Real unit="m" start="-0.05"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="ankleAct.F" valueReference="129" description="Force of the ankle actuator, positive pushing the attachments apart (with actuators on both legs: their sum)" causality="input" variability="continuous">
      <Real unit="N" start="0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="ankleAct.length" valueReference="130" description="Distance between the attachment points of the ankle actuator" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="ankleAct.rate" valueReference="131" description="Rate of change of the ankle actuator length" causality="output" variability="continuous">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="ankleAct.arm" valueReference="132" description="Moment arm d(length)/d(ankle.q): ankle torque = F*arm" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="COM_x" valueReference="133" description="Centre of mass of the whole body (with feet and extra masses), forward of the ankle" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="COM_y" valueReference="134" description="Centre of mass of the whole body, above the ankle" causality="output" variability="continuous">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="GRF_x" valueReference="135" description="Ground reaction force on the feet, forward component" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="GRF_y" valueReference="136" description="Ground reaction force on the feet, vertical component (body weight when static)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="hipAct.Fx" valueReference="137" description="Forward (world x) component of the hip actuator&apos;s force on its upper attachment point (F along the line from the lower point)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="hipAct.Fy" valueReference="138" description="Vertical (world y) component of the hip actuator&apos;s force on its upper attachment point (F along the line from the lower point)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="kneeAct.Fx" valueReference="139" description="Forward (world x) component of the knee actuator&apos;s force on its upper attachment point (F along the line from the lower point)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="kneeAct.Fy" valueReference="140" description="Vertical (world y) component of the knee actuator&apos;s force on its upper attachment point (F along the line from the lower point)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="ankleAct.Fx" valueReference="141" description="Forward (world x) component of the ankle actuator&apos;s force on its upper attachment point (F along the line from the lower point)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="ankleAct.Fy" valueReference="142" description="Vertical (world y) component of the ankle actuator&apos;s force on its upper attachment point (F along the line from the lower point)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="hip.Rx" valueReference="143" description="Joint reaction at the hip, forward (world x) component: force of the thigh on the HAT (actuator forces not included)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="hip.Ry" valueReference="144" description="Joint reaction at the hip, vertical (world y) component: force of the thigh on the HAT (actuator forces not included)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="knee.Rx" valueReference="145" description="Joint reaction at the knee, forward (world x) component: force of the shank on the thigh (actuator forces not included)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="knee.Ry" valueReference="146" description="Joint reaction at the knee, vertical (world y) component: force of the shank on the thigh (actuator forces not included)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="ankle.Rx" valueReference="147" description="Joint reaction at the ankle, forward (world x) component: force of the feet on the shank (actuator forces not included)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="ankle.Ry" valueReference="148" description="Joint reaction at the ankle, vertical (world y) component: force of the feet on the shank (actuator forces not included)" causality="output" variability="continuous">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="der(ankle.q_free)" valueReference="149" description="time derivative of ankle.q_free" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="103"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="der(ankle.w_free)" valueReference="150" description="time derivative of ankle.w_free" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="104"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="der(knee.q_free)" valueReference="151" description="time derivative of knee.q_free" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="105"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="der(knee.w_free)" valueReference="152" description="time derivative of knee.w_free" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="106"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="der(hip.q_free)" valueReference="153" description="time derivative of hip.q_free" causality="local" variability="continuous">
      <Real unit="rad/s" derivative="107"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="der(hip.w_free)" valueReference="154" description="time derivative of hip.w_free" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="108"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="solver.relativeTolerance" valueReference="155" description="Relative tolerance of the internal integrator (Co-Simulation only); a tighter tolerance from fmi2SetupExperiment takes precedence" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="1e-12" max="0.01"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="54" dependencies="51 103" dependenciesKind="dependent dependent"/>
      <Unknown index="55" dependencies="52 104" dependenciesKind="dependent dependent"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="58"/>
      <Unknown index="59"/>
      <Unknown index="60"/>
      <Unknown index="75" dependencies="72 105" dependenciesKind="dependent dependent"/>
      <Unknown index="76" dependencies="73 106" dependenciesKind="dependent dependent"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="96" dependencies="93 107" dependenciesKind="dependent dependent"/>
      <Unknown index="97" dependencies="94 108" dependenciesKind="dependent dependent"/>
      <Unknown index="98"/>
      <Unknown index="99"/>
      <Unknown index="100"/>
      <Unknown index="101"/>
      <Unknown index="102"/>
      <Unknown index="115" dependencies="93 107" dependenciesKind="dependent dependent"/>
      <Unknown index="116" dependencies="93 94 107 108" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="93 107" dependenciesKind="dependent dependent"/>
      <Unknown index="123" dependencies="72 105" dependenciesKind="dependent dependent"/>
      <Unknown index="124" dependencies="72 73 105 106" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="72 105" dependenciesKind="dependent dependent"/>
      <Unknown index="131" dependencies="51 103" dependenciesKind="dependent dependent"/>
      <Unknown index="132" dependencies="51 52 103 104" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="51 103" dependenciesKind="dependent dependent"/>
      <Unknown index="134"/>
      <Unknown index="135"/>
      <Unknown index="136"/>
      <Unknown index="137"/>
      <Unknown index="138"/>
      <Unknown index="139"/>
      <Unknown index="140"/>
      <Unknown index="141"/>
      <Unknown index="142"/>
      <Unknown index="143"/>
      <Unknown index="144"/>
      <Unknown index="145"/>
      <Unknown index="146"/>
      <Unknown index="147"/>
      <Unknown index="148"/>
      <Unknown index="149"/>
    </Outputs>
    <Derivatives>
      <Unknown index="150" dependencies="104" dependenciesKind="dependent"/>
      <Unknown index="151" dependencies="49 50 70 71 72 73 74 91 92 93 94 95 103 104 105 106 107 108 114 122 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="106" dependenciesKind="dependent"/>
      <Unknown index="153" dependencies="49 50 51 52 53 70 71 91 92 93 94 95 103 104 105 106 107 108 114 122 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="108" dependenciesKind="dependent"/>
      <Unknown index="155" dependencies="49 50 51 52 53 70 71 72 73 74 91 92 103 104 105 106 107 108 114 122 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="14" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="15" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="16" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 51 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 52 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="57" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="58" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="59" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="60" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="75" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 72 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="76" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 73 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="77" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="78" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="79" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 70 71 72 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 122 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 93 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 94 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 91 92 93 109 110 111 112 113 114 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 93 94 95 109 110 111 112 113 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 93 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 93 94 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 93 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 72 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 72 73 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 72 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 51 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 51 52 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 51 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 51 61 62 63 64 65 66 67 68 69 72 82 83 84 85 86 87 88 89 90 93 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 51 61 62 63 64 65 66 67 68 69 72 82 83 84 85 86 87 88 89 90 93 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="137" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="138" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 51 61 62 63 64 65 66 67 68 69 72 82 83 84 85 86 87 88 89 90 93 109 110 111 112 113 114 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="139" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 51 61 62 63 64 65 66 67 68 69 72 82 83 84 85 86 87 88 89 90 93 109 110 111 112 113 114 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="140" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 51 61 62 63 64 65 66 67 68 69 72 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 122 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="141" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 51 61 62 63 64 65 66 67 68 69 72 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 122 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="142" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 51 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="143" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 51 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="144" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="145" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="146" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="147" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="148" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="149" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="150" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="151" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="152" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="153" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 82 83 84 85 86 87 88 89 90 91 92 93 94 95 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="154" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 61 62 63 64 65 66 67 68 69 82 83 84 85 86 87 88 89 90 109 110 111 112 113 118 119 120 121 126 127 128 129" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="155" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 18 19 20 21 22 23 24 29 30 31 32 33 34 35 40 41 42 43 44 45 46 47 48 49 50 51 52 53 61 62 63 64 65 66 67 68 69 70 71 72 73 74 82 83 84 85 86 87 88 89 90 91 92 109 110 111 112 113 114 118 119 120 121 122 126 127 128 129 130" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
