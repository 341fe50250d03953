<?xml version="1.0" encoding="UTF-8"?>
<!--
  Hand-written FMI 2.0 model description of the sprung mass: the isolator of Fig. 2.5b split at
  the strut, the partner that turns HydropneumaticStrut into the isolator inside a
  co-simulation. The single source of truth of this FMU's interface. build.rs validates it, adds
  the guid, generationTool and the derived ModelStructure, and generates the Rust tables from it.
  Do not write guid or ModelStructure here.
  Value references: 301+ model parameters (303-308 the excitation group, as in the isolator),
  401+ inputs, 501+ body outputs (as in the isolator), 511+ strut motion outputs.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SprungMass"
  description="Sprung mass on a moving base (F. R. Joo, Fig. 2.5b split at the strut): a rigid body of mass M under gravity carried by the strut force F, whose base follows the Ch. 3.3 excitations (rounded step, rounded pulse, harmonic) or the base-motion inputs; outputs the strut's compression s, rate v and acceleration a for HydropneumaticStrut"
  author="hydropneumatic contributors"
  version="0.1.0"
  license="MIT"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="SprungMass"
    needsExecutionTool="false"
    canHandleVariableCommunicationStepSize="true"
    canInterpolateInputs="true"
    maxOutputDerivativeOrder="1"
    canRunAsynchronuously="false"
    canBeInstantiatedOnlyOncePerProcess="false"
    canNotUseMemoryManagementFunctions="true"
    canGetAndSetFMUstate="true"
    canSerializeFMUstate="true"
    providesDirectionalDerivative="false"/>

  <UnitDefinitions>
    <Unit name="m"><BaseUnit m="1"/><DisplayUnit name="mm" factor="1000"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="mm/s" factor="1000"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/><DisplayUnit name="g" factor="0.1019367991845056"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/><DisplayUnit name="kN" factor="0.001"/></Unit>
    <Unit name="s"><BaseUnit s="1"/><DisplayUnit name="ms" factor="1000"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="ExcitationKind" description="Base motion of the sprung mass">
      <Enumeration>
        <Item name="input" value="1" description="Base motion from the inputs z_o, v_o, a_o"/>
        <Item name="rounded_step" value="2" description="Rounded step displacement (eq. 3.5)"/>
        <Item name="rounded_pulse" value="3" description="Rounded pulse displacement (eq. 3.6, velocity per note N9)"/>
        <Item name="harmonic" value="4" description="z_o = Z sin(2 pi f (t - t_0)) from rest"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ForceExtrapolation" description="How the strut force input F moves over a communication step">
      <Enumeration>
        <Item name="hold" value="1" description="FMI's default: F held over the step, or moved along the derivative the host sets (fmi2SetRealInputDerivatives)"/>
        <Item name="linear" value="2" description="F moved along the slope between the last two communication points, (F(t_n) - F(t_n-1))/(t_n - t_n-1); held over the first step; a host-set derivative is ignored"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Errors: invalid parameters or inputs, illegal call sequences, failed steps"/>
    <Category name="logStatusWarning" description="Warnings: suspicious but legal settings"/>
    <Category name="logEvents" description="Noteworthy moments of a run"/>
    <Category name="logAll" description="Every message, including verbose diagnostics of each call"/>
  </LogCategories>

  <!-- 10 s of the 0.05 m, 1 Hz harmonic base motion, as the isolator -->
  <DefaultExperiment startTime="0" stopTime="10" tolerance="1e-6" stepSize="0.001"/>

  <ModelVariables>
    <ScalarVariable name="M" valueReference="301" causality="parameter" variability="fixed"
      description="M: sprung mass carried by the strut (eqs. 2.1, 2.38); the strut's F_static must be M g for the system to start at rest">
      <Real unit="kg" start="500" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.kind" valueReference="303" causality="parameter" variability="fixed"
      description="Base excitation: inputs z_o/v_o/a_o, rounded step (eq. 3.5), rounded pulse (eq. 3.6) or harmonic; codes: input = 1, rounded_step = 2, rounded_pulse = 3, harmonic = 4">
      <Integer start="4" min="1" max="4"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="ExcitationKind"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="excitation.Z" valueReference="304" causality="parameter" variability="fixed"
      description="Z: amplitude of the base excitation, positive raises the base (eqs. 3.5, 3.6; note N9)">
      <Real unit="m" displayUnit="mm" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.nu" valueReference="305" causality="parameter" variability="fixed"
      description="nu: shock severity of the rounded step and pulse (eqs. 3.5, 3.6)">
      <Real start="15" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.omega_o" valueReference="306" causality="parameter" variability="fixed"
      description="omega_o: reference frequency of the rounded step and pulse, the static natural frequency sqrt(K_lin/M) of the Table 2.1 isolator (eqs. 3.5, 3.6; note N9)">
      <Real unit="rad/s" start="7.9159" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.f" valueReference="307" causality="parameter" variability="fixed"
      description="f: frequency of the harmonic base excitation">
      <Real unit="Hz" start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="excitation.t_0" valueReference="308" causality="parameter" variability="fixed"
      description="t_0: time at which the base excitation starts; the base is at rest before">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_extrapolation" valueReference="309" causality="parameter" variability="fixed"
      description="How the strut force F moves over a communication step: hold (FMI's default) or linear (the slope of the last two communication points: second-order coupling in a master that holds inputs; see docs/cosimulation.md); codes: hold = 1, linear = 2">
      <Integer start="1" min="1" max="2"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="ForceExtrapolation"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="F" valueReference="401" causality="input" variability="continuous"
      description="F: strut force on the mass including the static load, positive pushing the mass up (compression positive: HydropneumaticStrut's output strut.F); the start value is the static load M g of the default M = 500 kg; range [-1e7, 1e7] N">
      <Real unit="N" displayUnit="kN" start="4905" min="-10000000" max="10000000"/>
    </ScalarVariable>
    <ScalarVariable name="z_o" valueReference="402" causality="input" variability="continuous"
      description="z_o: base displacement from static equilibrium, upward positive (used when excitation.kind = input); range [-10, 10] m">
      <Real unit="m" displayUnit="mm" start="0" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="v_o" valueReference="403" causality="input" variability="continuous"
      description="Base velocity dz_o/dt (used when excitation.kind = input); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="a_o" valueReference="404" causality="input" variability="continuous"
      description="Base acceleration d2z_o/dt2 (used when excitation.kind = input); range [-1e4, 1e4] m/s2 (about 1000 g)">
      <Real unit="m/s2" start="0" min="-10000" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="z_p" valueReference="501" causality="output" variability="continuous" initial="calculated"
      description="z_p: displacement of the mass from static equilibrium, upward positive">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="v_p" valueReference="502" causality="output" variability="continuous" initial="calculated"
      description="Velocity of the mass, upward positive">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="a_p" valueReference="503" causality="output" variability="continuous" initial="calculated"
      description="Acceleration of the mass, upward positive: (F - M g)/M (eqs. 2.15, 2.38)">
      <Real unit="m/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="F" parameters="M"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="z_base" valueReference="504" causality="output" variability="continuous" initial="calculated"
      description="Base displacement actually applied (excitation or input z_o), upward positive">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="z_o" parameters="excitation.kind"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="v_base" valueReference="505" causality="output" variability="continuous" initial="calculated"
      description="Base velocity actually applied">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="v_o" parameters="excitation.kind"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="a_base" valueReference="506" causality="output" variability="continuous" initial="calculated"
      description="Base acceleration actually applied">
      <Real unit="m/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="a_o" parameters="excitation.kind"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="s" valueReference="511" causality="output" variability="continuous" initial="calculated"
      description="Strut compression s = z_base - z_p, positive when the strut shortens (HydropneumaticStrut's input s)">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="z_o" parameters="excitation.kind"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="v" valueReference="512" causality="output" variability="continuous" initial="calculated"
      description="Strut compression rate v = v_base - v_p (HydropneumaticStrut's input v)">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="v_o" parameters="excitation.kind"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="a" valueReference="513" causality="output" variability="continuous" initial="calculated"
      description="Strut compression acceleration a = a_base - a_p, depending directly on the input F (HydropneumaticStrut's input a: with its floating-piston inertia this closes an algebraic loop)">
      <Real unit="m/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="F a_o" parameters="M excitation.kind"/></Tool></Annotations>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
