<?xml version="1.0" encoding="UTF-8"?>
<!-- The source of truth for names, value references, ranges and start values.
     fmu/vrgen.c turns it into the glue's variable table at build time; tests/fmu checks that
     it agrees with drum.h and drum_param_table(). Bounds: FMI 2.0 has only closed bounds, so
     an open bound of the model (R > 0) is written as its limit and the FMU rejects the limit
     itself with a message naming the open range. -->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="RotatingDrum"
  guid="{26561ec1-21f0-4c99-b1cb-88a35716b36a}"
  description="Granular pile in a half-filled rotating drum: depth-averaged inertial avalanche model with mu(I) rheology and wall friction"
  generationTool="drumfmu"
  version="0.1.0"
  numberOfEventIndicators="0">

  <CoSimulation
    modelIdentifier="RotatingDrum"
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit rad="1" s="-1"/>
    </Unit>
    <Unit name="m2/s">
      <BaseUnit m="2" s="-1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="Angle">
      <Real quantity="Angle" unit="rad" displayUnit="deg"/>
    </SimpleType>
    <SimpleType name="Length">
      <Real quantity="Length" unit="m" displayUnit="mm"/>
    </SimpleType>
    <SimpleType name="AngularVelocity">
      <Real quantity="AngularVelocity" unit="rad/s"/>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logEvents" description="Avalanche releases and stops"/>
    <Category name="logSolver" description="Integrator statistics and step-size trouble"/>
    <Category name="logStatusWarning" description="Messages returned with fmi2Warning (always reported)"/>
    <Category name="logStatusError" description="Messages returned with fmi2Error or fmi2Discard (always reported)"/>
    <Category name="logAll" description="Every message of every category"/>
    <Category name="logFmiCalls" description="A trace of the fmi2 functions called"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="600" stepSize="0.01" tolerance="1e-06"/>

  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="Omega" valueReference="0" causality="input" variability="continuous"
      description="Drum rotation rate; held constant over each communication step">
      <Real declaredType="AngularVelocity" unit="rad/s" start="0.02"/>
    </ScalarVariable>

    <!-- outputs, index 2 to 9 -->
    <ScalarVariable name="theta" valueReference="1" causality="output" variability="continuous"
      description="Pile angle: inclination of the least-squares line through the free surface">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="flux" valueReference="2" causality="output" variability="continuous"
      description="Width-specific flux Q across the drum's centre line x = 0">
      <Real unit="m2/s"/>
    </ScalarVariable>
    <ScalarVariable name="torque" valueReference="3" causality="output" variability="continuous"
      description="Load torque of the bed on the drive">
      <Real unit="N.m"/>
    </ScalarVariable>
    <ScalarVariable name="theta_dot" valueReference="4" causality="output" variability="continuous"
      description="Rate of change of the pile angle">
      <Real declaredType="AngularVelocity" unit="rad/s"/>
    </ScalarVariable>
    <ScalarVariable name="flowing" valueReference="5" causality="output" variability="discrete"
      description="True while an avalanche flows, false while the pile is at rest">
      <Boolean/>
    </ScalarVariable>
    <ScalarVariable name="avalanches" valueReference="6" causality="output" variability="discrete"
      description="Number of avalanches released so far">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="theta_stop" valueReference="7" causality="output" variability="discrete"
      description="Pile angle at the end of the last avalanche; theta_0 before the first">
      <Real declaredType="Angle" unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <ScalarVariable name="depth" valueReference="8" causality="output" variability="continuous"
      description="Depth D of the flowing layer at x = 0">
      <Real declaredType="Length" unit="m" displayUnit="mm"/>
    </ScalarVariable>

    <!-- parameters, index 10 to 24 -->
    <ScalarVariable name="R" valueReference="9" causality="parameter" variability="fixed" initial="exact"
      description="Drum radius, R &gt; 0; with N cells, fmi2ExitInitializationMode refuses a radius whose grid second moment (2/3) R^3 (1 - 1/N^2) underflows below N DBL_MIN (R below 1.9e-102 m at N = 200, 2.4e-101 m at N = 100000)">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0" max="10" start="0.144"/>
    </ScalarVariable>
    <ScalarVariable name="W" valueReference="10" causality="parameter" variability="fixed" initial="exact"
      description="Drum width, W &gt; 0 (a warning when W &gt; R: the wall-friction model assumes a narrow drum)">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0" max="10" start="0.11"/>
    </ScalarVariable>
    <ScalarVariable name="d" valueReference="11" causality="parameter" variability="fixed" initial="exact"
      description="Grain diameter, d &gt; 0">
      <Real declaredType="Length" unit="m" displayUnit="mm" min="0" max="0.1" start="0.003"/>
    </ScalarVariable>
    <ScalarVariable name="theta1" valueReference="12" causality="parameter" variability="fixed" initial="exact"
      description="Static friction angle, mu1 = tan(theta1); 0 &lt; theta1 &lt; theta2">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="0" max="1.5707963267948966" start="0.4276056667386107"/>
    </ScalarVariable>
    <ScalarVariable name="theta2" valueReference="13" causality="parameter" variability="fixed" initial="exact"
      description="Dynamic friction angle, mu2 = tan(theta2); theta1 &lt; theta2 &lt; 90 deg">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="0" max="1.5707963267948966" start="0.6981317007977318"/>
    </ScalarVariable>
    <ScalarVariable name="I0" valueReference="14" causality="parameter" variability="fixed" initial="exact"
      description="Rate constant of the mu(I) rheology, I0 &gt; 0">
      <Real min="0" max="100" start="0.279"/>
    </ScalarVariable>
    <ScalarVariable name="mu_w" valueReference="15" causality="parameter" variability="fixed" initial="exact"
      description="Wall friction coefficient, 0 &lt; mu_w &lt;= tan(theta1); mu_w / W must not underflow below DBL_MIN">
      <Real min="0" max="100" start="0.17317597710238217"/>
    </ScalarVariable>
    <ScalarVariable name="theta_start" valueReference="16" causality="parameter" variability="fixed" initial="exact"
      description="Release angle: the resting pile starts to flow when abs(theta) reaches it; theta1 &lt; theta_start &lt; 90 deg">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="0" max="1.5707963267948966" start="0.6108652381980153"/>
    </ScalarVariable>
    <ScalarVariable name="theta_0" valueReference="17" causality="parameter" variability="fixed" initial="exact"
      description="Initial pile angle, pile at rest and flat; abs(theta_0) &lt; theta_start">
      <Real declaredType="Angle" unit="rad" displayUnit="deg" min="-1.5707963267948966" max="1.5707963267948966" start="0.5235987755982988"/>
    </ScalarVariable>
    <ScalarVariable name="g" valueReference="18" causality="parameter" variability="fixed" initial="exact"
      description="Gravitational acceleration, g &gt; 0">
      <Real unit="m/s2" min="0" max="1000" start="9.81"/>
    </ScalarVariable>
    <ScalarVariable name="rho_b" valueReference="19" causality="parameter" variability="fixed" initial="exact"
      description="Bulk density of the bed, rho_b &gt; 0; used for the torque and the inertia only">
      <Real unit="kg/m3" min="0" max="100000" start="1500"/>
    </ScalarVariable>
    <ScalarVariable name="N" valueReference="20" causality="parameter" variability="fixed" initial="exact"
      description="Number of grid cells across the drum; even, so that a cell face sits at x = 0">
      <Integer min="4" max="100000" start="200"/>
    </ScalarVariable>
    <ScalarVariable name="rtol" valueReference="21" causality="parameter" variability="fixed" initial="exact"
      description="Relative tolerance of the integrator">
      <Real min="1e-14" max="0.1" start="1e-06"/>
    </ScalarVariable>
    <ScalarVariable name="u_reg" valueReference="22" causality="parameter" variability="fixed" initial="exact"
      description="Velocity scale over which the Coulomb friction sign is regularised, u_reg &gt; 0">
      <Real unit="m/s" min="1e-09" max="0.01" start="0.0001"/>
    </ScalarVariable>
    <ScalarVariable name="max_steps" valueReference="23" causality="parameter" variability="fixed" initial="exact"
      description="Integrator steps allowed within one communication step, whichever integrator runs; past it the step is discarded">
      <Integer min="1" max="1000000000" start="500000"/>
    </ScalarVariable>

    <!-- diagnostics, index 25 to 29 -->
    <ScalarVariable name="mass" valueReference="24" causality="local" variability="continuous"
      description="Integral of the surface h over the drum; zero to round-off (mass conservation check)">
      <Real unit="m2"/>
    </ScalarVariable>
    <ScalarVariable name="moment" valueReference="25" causality="local" variability="continuous"
      description="Integral of x h over the drum; zero to round-off (the pile angle is that of the least-squares line)">
      <Real unit="m3"/>
    </ScalarVariable>
    <ScalarVariable name="steps" valueReference="26" causality="local" variability="discrete"
      description="Integrator steps taken so far">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="rhs_evals" valueReference="27" causality="local" variability="discrete"
      description="Right-hand-side evaluations so far">
      <Integer/>
    </ScalarVariable>
    <ScalarVariable name="jac_evals" valueReference="28" causality="local" variability="discrete"
      description="Jacobian evaluations so far">
      <Integer/>
    </ScalarVariable>

    <!-- integrator and projection stepper, indices 30 to 32 -->
    <ScalarVariable name="solver" valueReference="29" causality="parameter" variability="fixed" initial="exact"
      description="Integrator of the flowing regime: 1 auto (the projection stepper while faces arrest, CVODE once every face has slid for a dwell time), 2 projection (explicit transport, exact Coulomb friction, only), 3 cvode (BDF with the friction regularised over u_reg, only)">
      <Integer min="1" max="3" start="1"/>
    </ScalarVariable>
    <ScalarVariable name="cfl" valueReference="30" causality="parameter" variability="fixed" initial="exact"
      description="Projection stepper: Courant number of its time step, dt = cfl dx / (fastest wave speed), 0 &lt; cfl &lt;= 0.6">
      <Real min="0" max="0.6" start="0.4"/>
    </ScalarVariable>
    <ScalarVariable name="order" valueReference="31" causality="parameter" variability="fixed" initial="exact"
      description="Projection stepper: order of the scheme, 1 upwind advection and symplectic Euler, 2 MUSCL (monotonized-central slopes) with trapezoidal forces">
      <Integer min="1" max="2" start="2"/>
    </ScalarVariable>

    <!-- fidelity level, index 33 -->
    <ScalarVariable name="model" valueReference="32" causality="parameter" variability="fixed" initial="exact"
      description="Fidelity level: 1 inertial (the depth-averaged avalanche model), 2 quasi_steady (no PDE: theta relaxes towards the steady TSS angle of the current Omega, O(1) per step, for long runs that need the mean load; valid in continuous flow). An Integer, not an Enumeration: INTO-CPS Maestro 2's Initializer fails on Enumeration parameters">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>

    <!-- initial state, index 34 -->
    <ScalarVariable name="start" valueReference="33" causality="parameter" variability="fixed" initial="exact"
      description="Initial state: 1 rest (the pile at rest and flat at theta_0), 2 steady (steady continuous flow at the Omega set before the first doStep, so that a user of the continuous regime skips the transient; at Omega = 0 a warning, and the pile starts at rest)">
      <Integer min="1" max="2" start="1"/>
    </ScalarVariable>

    <!-- output, index 35 -->
    <ScalarVariable name="inertia" valueReference="34" causality="output" variability="continuous"
      description="Moment of inertia of the bed about the drum axis, for a drive that adds it to its own">
      <Real unit="kg.m2"/>
    </ScalarVariable>
  </ModelVariables>

  <ModelStructure>
    <!-- Which outputs the input Omega (index 1) reaches directly, within one instant: only
         theta_dot = Omega - F / M2 (docs/model.md section 3), with the constant factor 1. The
         others follow from the state, which Omega changes only over a doStep, so a master that
         looks for algebraic loops may feed them back to Omega. -->
    <Outputs>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies="1" dependenciesKind="constant"/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="35" dependencies=""/>
    </Outputs>
    <!-- FMI 2.0: outputs with initial calculated or approx, calculated parameters, and (for
         Model Exchange) states and derivatives. Locals are not listed. No dependencies are
         given here: at initialisation the outputs follow from the parameters and theta_dot
         from Omega too, so they may depend on every known, which is what an absent list says. -->
    <InitialUnknowns>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="35"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
