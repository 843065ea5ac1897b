<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Mass"
  guid="{57b3a490-0440-410b-b9d9-b85e7a3491a2}"
  description="A body with inertia and internal viscous damping, m*der(v) = F - c*v, der(x) = v; exact co-simulation steps; a foreign C FMU of exosim's tests"
  generationTool="hand-written C (exosim tests/fmus)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <ModelExchange
    modelIdentifier="Mass"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="false"
    providesDirectionalDerivative="false"/>

  <CoSimulation
    modelIdentifier="Mass"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="1"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="false"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Refused calls"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="0.2" stepSize="0.001"/>

  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="x" valueReference="0" causality="output" variability="continuous" initial="calculated"
      description="Position, a state; x(0) = x0">
      <Real unit="m"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="der(x)" valueReference="1" causality="local" variability="continuous" initial="calculated"
      description="Derivative of x (= v)">
      <Real derivative="1" unit="m/s"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="v" valueReference="2" causality="output" variability="continuous" initial="calculated"
      description="Velocity, a state; v(0) = v0">
      <Real unit="m/s"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="der(v)" valueReference="3" causality="local" variability="continuous" initial="calculated"
      description="Derivative of v: (F - c*v)/m">
      <Real derivative="3" unit="m/s2"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="F" valueReference="4" causality="input" variability="continuous"
      description="External force on the body">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="m" valueReference="5" causality="parameter" variability="fixed" initial="exact"
      description="Mass (&gt; 0)">
      <Real start="20" unit="kg"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="c" valueReference="6" causality="parameter" variability="fixed" initial="exact"
      description="Viscous damping coefficient; 2*0.05*sqrt(2e7*20): damping ratio 0.05 with a spring of 2e7 N/m">
      <Real start="2000" unit="N.s/m" min="0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="x0" valueReference="7" causality="parameter" variability="fixed" initial="exact"
      description="Initial position">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="v0" valueReference="8" causality="parameter" variability="fixed" initial="exact"
      description="Initial velocity">
      <Real start="0.1" unit="m/s"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <!-- the outputs are the states: no direct feedthrough from F -->
    <Outputs>
      <Unknown index="1" dependencies="1" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="3" dependenciesKind="dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="2" dependencies="3" dependenciesKind="dependent"/>
      <Unknown index="4" dependencies="3 5" dependenciesKind="dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="1" dependencies="8" dependenciesKind="dependent"/>
      <Unknown index="2" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="3" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="4" dependencies="5 6 7 9" dependenciesKind="dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
