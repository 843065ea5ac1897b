<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PidController" guid="{f0404bc2-606a-117d-1566-fd1a30d0d2a8}" description="PID controller with limited output, anti-windup compensation, setpoint weighting and optional feed-forward: the behaviour of Modelica.Blocks.Continuous.LimPID." generationTool="exosim 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="PidController" completedIntegratorStepNotNeeded="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true"/>
  <CoSimulation modelIdentifier="PidController" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="Init">
      <Enumeration>
        <Item name="NoInit" value="1"/>
        <Item name="SteadyState" value="2"/>
        <Item name="InitialState" value="3"/>
        <Item name="InitialOutput" value="4"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SimpleController">
      <Enumeration>
        <Item name="P" value="1"/>
        <Item name="PI" value="2"/>
        <Item name="PD" value="3"/>
        <Item name="PID" value="4"/>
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
    <ScalarVariable name="controllerType" valueReference="0" description="Type of controller: 1 = P, 2 = PI, 3 = PD, 4 = PID" causality="parameter" variability="fixed">
      <Enumeration declaredType="SimpleController" start="4" min="1" max="4"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="k" valueReference="1" description="Gain of controller, must be non-zero" causality="parameter" variability="fixed">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="Ti" valueReference="2" description="Time constant of the integrator" causality="parameter" variability="fixed">
      <Real unit="s" start="0.5" min="1e-12"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="Td" valueReference="3" description="Time constant of the derivative block" causality="parameter" variability="fixed">
      <Real unit="s" start="0.1" min="0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="yMax" valueReference="4" description="Upper limit of output" causality="parameter" variability="fixed">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="symmetricLimits" valueReference="5" description="true: yMin = -yMax (the yMin parameter is ignored); false: yMin as given" causality="parameter" variability="fixed">
      <Boolean start="true"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="yMin" valueReference="6" description="Lower limit of output (used only when symmetricLimits = false)" causality="parameter" variability="fixed">
      <Real start="-1"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="wp" valueReference="7" description="Set-point weight for the proportional block (0..1)" causality="parameter" variability="fixed">
      <Real unit="1" start="1" min="0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="wd" valueReference="8" description="Set-point weight for the derivative block (0..1)" causality="parameter" variability="fixed">
      <Real unit="1" start="0" min="0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="Ni" valueReference="9" description="Ni*Ti is the time constant of the anti-windup compensation" causality="parameter" variability="fixed">
      <Real unit="1" start="0.9" min="1e-12"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="Nd" valueReference="10" description="The higher Nd, the more ideal the derivative block" causality="parameter" variability="fixed">
      <Real unit="1" start="10" min="1e-12"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="withFeedForward" valueReference="11" description="Use the feed-forward input u_ff" causality="parameter" variability="fixed">
      <Boolean start="false"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="kFF" valueReference="12" description="Gain of the feed-forward input" causality="parameter" variability="fixed">
      <Real start="1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="initType" valueReference="13" description="Initialization: 1 = NoInit, 2 = SteadyState, 3 = InitialState, 4 = InitialOutput" causality="parameter" variability="fixed">
      <Enumeration declaredType="Init" start="3" min="1" max="4"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="xi_start" valueReference="14" description="Initial or guess value of the integrator state x_i" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="xd_start" valueReference="15" description="Initial or guess value of the derivative filter state x_d" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="y_start" valueReference="16" description="Initial value of the output (initType = InitialOutput)" causality="parameter" variability="fixed">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="u_s" valueReference="17" description="Connector of setpoint input signal" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="u_m" valueReference="18" description="Connector of measurement input signal" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="u_ff" valueReference="19" description="Optional connector of feed-forward input signal" causality="input" variability="continuous">
      <Real start="0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="y" valueReference="20" description="Connector of actuator output signal" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="y_unlimited" valueReference="21" description="Controller output before the limiter (includes feed-forward)" causality="output" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="x_i" valueReference="22" description="State of the integrator (output of the I block before the gain k)" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="x_d" valueReference="23" description="State of the derivative filter" causality="local" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="der(x_i)" valueReference="24" description="time derivative of x_i" causality="local" variability="continuous">
      <Real unit="1/s" derivative="23"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="der(x_d)" valueReference="25" description="time derivative of x_d" causality="local" variability="continuous">
      <Real unit="1/s" derivative="24"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="solver.relativeTolerance" valueReference="26" description="Relative tolerance of the internal integrator (Co-Simulation only); a tighter tolerance from fmi2SetupExperiment takes precedence" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1e-6" min="1e-12" max="0.01"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="21" dependencies="18 19 20 23 24" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="18 19 20 23 24" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="25" dependencies="18 19 20 23 24" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="18 19 24" dependenciesKind="dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="24" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="25" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="26" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
