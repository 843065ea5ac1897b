<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Spring"
  guid="{49009e9b-8c4f-4d3c-9e2b-0f6d8b1a7c53}"
  description="A stiff force element with a state, like an oil column, der(F) = -k*v; exact co-simulation steps; a foreign C FMU of exosim's tests"
  generationTool="hand-written C (exosim tests/fmus)"
  variableNamingConvention="flat"
  numberOfEventIndicators="0">

  <ModelExchange
    modelIdentifier="Spring"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="false"
    providesDirectionalDerivative="false"/>

  <CoSimulation
    modelIdentifier="Spring"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="1"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="false"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Refused calls"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="0.001" stepSize="1e-05"/>

  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="F" valueReference="0" causality="output" variability="continuous" initial="calculated"
      description="Force, a state; F(0) = F0">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="der(F)" valueReference="1" causality="local" variability="continuous" initial="calculated"
      description="Derivative of F: -k*v">
      <Real derivative="1" unit="N/s"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="x" valueReference="2" causality="input" variability="continuous"
      description="Position of the moving end (accepted, does not enter the model)">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="v" valueReference="3" causality="input" variability="continuous"
      description="Velocity of the moving end">
      <Real start="0" unit="m/s"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="k" valueReference="4" causality="parameter" variability="fixed" initial="exact"
      description="Stiffness">
      <Real start="2e7" unit="N/m"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="F0" valueReference="5" causality="parameter" variability="fixed" initial="exact"
      description="Initial force">
      <Real start="0" unit="N"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <!-- the output is the state: no direct feedthrough from x or v -->
    <Outputs>
      <Unknown index="1" dependencies="1" dependenciesKind="dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="2" dependencies="4" dependenciesKind="dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="1" dependencies="6" dependenciesKind="dependent"/>
      <Unknown index="2" dependencies="4 5" dependenciesKind="dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>

</fmiModelDescription>
