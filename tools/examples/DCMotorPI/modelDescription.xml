<?xml version="1.0" encoding="UTF-8"?>
<!-- DCMotorPI: a DC motor with a PI speed controller, the drive of RotatingDrum.fmu in
     tools/examples/DrumMotor. Value references and start values must agree with
     motor_vars.h (tests/examples/check_motor_fmu.py checks them). -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="DCMotorPI"
  guid="{5f3e2a64-9d1c-4b7e-a0f2-6c1d8e4b9a31}"
  description="DC motor (armature R and L, torque constant Kt, rotor and load inertia) under PI speed control with a voltage limit and back-calculation anti-windup; solved exactly between limiter switches"
  generationTool="drumfmu"
  version="0.1.0"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="DCMotorPI"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="false"
    maxOutputDerivativeOrder="0"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="rad"><BaseUnit rad="1"/></Unit>
    <Unit name="rad/s"><BaseUnit rad="1" s="-1"/></Unit>
    <Unit name="s"><BaseUnit s="1"/></Unit>
    <Unit name="N.m"><BaseUnit kg="1" m="2" s="-2"/></Unit>
    <Unit name="A"><BaseUnit A="1"/></Unit>
    <Unit name="V"><BaseUnit kg="1" m="2" s="-3" A="-1"/></Unit>
    <Unit name="Ohm"><BaseUnit kg="1" m="2" s="-3" A="-2"/></Unit>
    <Unit name="H"><BaseUnit kg="1" m="2" s="-2" A="-2"/></Unit>
    <Unit name="N.m/A"><BaseUnit kg="1" m="2" s="-2" A="-1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N.m.s/rad"><BaseUnit kg="1" m="2" s="-1" rad="-1"/></Unit>
    <Unit name="V.s/rad"><BaseUnit kg="1" m="2" s="-2" A="-1" rad="-1"/></Unit>
    <Unit name="V/rad"><BaseUnit kg="1" m="2" s="-3" A="-1" rad="-1"/></Unit>
  </UnitDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Limiter switches"/>
    <Category name="logStatusWarning" description="Messages returned with fmi2Warning"/>
    <Category name="logStatusError" description="Messages returned with fmi2Error"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.01"/>

  <ModelVariables>
    <!-- index 1, 2: inputs -->
    <ScalarVariable name="Omega_ref" valueReference="0" causality="input" variability="continuous"
      description="Speed set point">
      <Real unit="rad/s" start="0.02"/>
    </ScalarVariable>
    <ScalarVariable name="T_load" valueReference="1" causality="input" variability="continuous"
      description="Load torque on the shaft; positive opposes positive Omega (RotatingDrum's torque)">
      <Real unit="N.m" start="0"/>
    </ScalarVariable>
    <!-- index 3 to 5: outputs -->
    <ScalarVariable name="Omega" valueReference="2" causality="output" variability="continuous"
      description="Shaft speed (the drum's rate: direct drive)">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="current" valueReference="3" causality="output" variability="continuous"
      description="Armature current">
      <Real unit="A"/>
    </ScalarVariable>
    <ScalarVariable name="voltage" valueReference="4" causality="output" variability="continuous"
      description="Armature voltage the controller applies, within +-V_max">
      <Real unit="V"/>
    </ScalarVariable>
    <!-- index 6 to 15: parameters -->
    <ScalarVariable name="R" valueReference="5" causality="parameter" variability="fixed" initial="exact"
      description="Armature resistance, 0 &lt; R">
      <Real unit="Ohm" min="0" max="10000" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="L" valueReference="6" causality="parameter" variability="fixed" initial="exact"
      description="Armature inductance, 0 &lt; L (L / R is the electrical time constant)">
      <Real unit="H" min="0" max="10" start="0.001"/>
    </ScalarVariable>
    <ScalarVariable name="Kt" valueReference="7" causality="parameter" variability="fixed" initial="exact"
      description="Torque constant, equal to the back-emf constant in V.s/rad, 0 &lt; Kt">
      <Real unit="N.m/A" min="0" max="1000" start="0.5"/>
    </ScalarVariable>
    <ScalarVariable name="J" valueReference="8" causality="parameter" variability="fixed" initial="exact"
      description="Rotor inertia with the drum's shell, 0 &lt; J">
      <Real unit="kg.m2" min="0" max="1000000" start="0.01"/>
    </ScalarVariable>
    <ScalarVariable name="J_load" valueReference="9" causality="parameter" variability="fixed" initial="exact"
      description="Inertia of the bed turning with the drum: a half-filled drum's half disc, rho_b W pi R^4 / 4 (0.056 kg.m2 for RotatingDrum's defaults)">
      <Real unit="kg.m2" min="0" max="1000000" start="0.056"/>
    </ScalarVariable>
    <ScalarVariable name="B" valueReference="10" causality="parameter" variability="fixed" initial="exact"
      description="Viscous friction of the bearings">
      <Real unit="N.m.s/rad" min="0" max="1000000" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="Kp" valueReference="11" causality="parameter" variability="fixed" initial="exact"
      description="Proportional gain of the speed controller">
      <Real unit="V.s/rad" min="0" max="1000000" start="100"/>
    </ScalarVariable>
    <ScalarVariable name="Ki" valueReference="12" causality="parameter" variability="fixed" initial="exact"
      description="Integral gain of the speed controller, 0 &lt; Ki">
      <Real unit="V/rad" min="0" max="100000000" start="2000"/>
    </ScalarVariable>
    <ScalarVariable name="V_max" valueReference="13" causality="parameter" variability="fixed" initial="exact"
      description="Voltage limit of the drive, 0 &lt; V_max">
      <Real unit="V" min="0" max="100000" start="24"/>
    </ScalarVariable>
    <ScalarVariable name="T_aw" valueReference="14" causality="parameter" variability="fixed" initial="exact"
      description="Tracking time constant of the back-calculation anti-windup, 0 &lt; T_aw">
      <Real unit="s" min="0" max="10000" start="0.05"/>
    </ScalarVariable>
    <!-- index 16 to 18: locals -->
    <ScalarVariable name="e_int" valueReference="15" causality="local" variability="continuous"
      description="Integral of the speed error, the controller's state">
      <Real unit="rad"/>
    </ScalarVariable>
    <ScalarVariable name="limiter" valueReference="16" causality="local" variability="discrete"
      description="Voltage limiter: -1 at -V_max, 0 unsaturated, 1 at +V_max">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="switches" valueReference="17" causality="local" variability="discrete"
      description="Limiter switches located so far">
      <Integer/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies="1"/>
    </Outputs>
    <!-- The balanced start: Omega = Omega_ref, the current that holds T_load, the voltage of
         that current with zero error. -->
    <InitialUnknowns>
      <Unknown index="3" dependencies="1"/>
      <Unknown index="4" dependencies="1 2 8 11"/>
      <Unknown index="5" dependencies="1 2 6 8 11 14"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
