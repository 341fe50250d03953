<?xml version="1.0" encoding="UTF-8"?>
<!--
  Hand-written FMI 2.0 model description of the semi-active controller of the hydropneumatic stations: the single source of truth of this FMU's
  interface. build.rs validates it, adds the guid, generationTool and the derived ModelStructure,
  and generates the Rust tables from it. Do not write guid or ModelStructure here.
  Value references: 301+ parameters, 401-405 strut rates, 406-410 mount velocities, 411-415 wheel velocities, 501-505 commands, 506-510 requested forces.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="SkyhookController"
  description="Semi-active controller for the TrackedVehicle FMU's hydropneumatic stations: from each station's strut compression rate, the hull's vertical velocity at the mount and the wheel's vertical velocity it commands the orifice-area factor station[i].u_orifice in [u_min, u_max]; passive, skyhook (Karnopp 1974), groundhook or hybrid laws, on-off or continuous. Static (algebraic): direct feedthrough"
  author="hydropneumatic contributors"
  version="0.1.0"
  license="MIT"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="SkyhookController"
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
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="mm/s" factor="1000"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/><DisplayUnit name="kN" factor="0.001"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/><DisplayUnit name="kN.s/m" factor="0.001"/></Unit>
    <Unit name="N.s2/m2"><BaseUnit kg="1" m="-1"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="ControlLaw" description="Semi-active damping law">
      <Enumeration>
        <Item name="passive" value="1" description="u = 1: the strut as designed"/>
        <Item name="skyhook" value="2" description="Damper c_sky to the sky on the hull: requests c_sky |v_mount| when station[i].v v_mount &lt; 0 (Karnopp, Crosby and Harwood 1974)"/>
        <Item name="groundhook" value="3" description="Damper c_gnd from the wheel to the ground: requests c_gnd |wheel v| when station[i].v wheel v &gt; 0 (Valasek et al. 1997; Koo, Ahmadian et al. 2004)"/>
        <Item name="hybrid" value="4" description="alpha times the skyhook request plus (1 - alpha) times the groundhook request (Goncalves and Ahmadian 2003)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ControlVariant" description="How a requested force becomes the command">
      <Enumeration>
        <Item name="on_off" value="1" description="u_min (strongest damping) while the law requests a force, u_max otherwise (Karnopp's two-state damper)"/>
        <Item name="continuous" value="2" description="The u whose orifice gives the requested force at the present rate, u = |v| sqrt(C_v/F_request) (eq. 3.9), clamped to [u_min, u_max]"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Errors: invalid parameters or inputs, illegal call sequences, failed steps"/>
    <Category name="logStatusWarning" description="Warnings: suspicious but legal settings"/>
    <Category name="logEvents" description="Noteworthy moments of a run"/>
    <Category name="logAll" description="Every message, including verbose diagnostics of each call"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="1" tolerance="1e-6" stepSize="0.001"/>

  <ModelVariables>
    <ScalarVariable name="mode" valueReference="301" causality="parameter" variability="fixed"
      description="Damping law: passive, skyhook, groundhook or hybrid; codes: passive = 1, skyhook = 2, groundhook = 3, hybrid = 4">
      <Integer start="2" min="1" max="4"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="ControlLaw"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="variant" valueReference="302" causality="parameter" variability="fixed"
      description="How the requested force becomes the command: on_off (u_min or u_max) or continuous (the orifice law solved for u); codes: on_off = 1, continuous = 2">
      <Integer start="2" min="1" max="2"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="ControlVariant"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="c_sky" valueReference="303" causality="parameter" variability="fixed"
      description="c_sky: skyhook damping coefficient along the strut axis">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="20000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="c_gnd" valueReference="304" causality="parameter" variability="fixed"
      description="c_gnd: groundhook damping coefficient along the strut axis">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="5000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="alpha" valueReference="305" causality="parameter" variability="fixed"
      description="alpha: hybrid weight, 1 pure skyhook, 0 pure groundhook (Goncalves and Ahmadian 2003)">
      <Real start="0.5" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="C_v" valueReference="306" causality="parameter" variability="fixed"
      description="C_v: velocity-squared damping coefficient of the strut at u = 1, A_p (rho/2) (A_p/(n C_d A_o))^2 (eq. 3.9); default the vehicle's Table 4.2 strut, 66977 N s2/m2; the orifice force at command u is C_v v^2/u^2">
      <Real unit="N.s2/m2" start="66977" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="u_min" valueReference="307" causality="parameter" variability="fixed"
      description="u_min: smallest command, the strongest damping (C_v/u_min^2); in (0, 10], at most u_max">
      <Real start="0.5" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="u_max" valueReference="308" causality="parameter" variability="fixed"
      description="u_max: largest command, the weakest damping (C_v/u_max^2); in [u_min, 10] (TrackedVehicle station[i].u_orifice accepts (0, 10])">
      <Real start="2" min="0" max="10"/>
    </ScalarVariable>

    <!-- Inputs (connect from TrackedVehicle) -->
    <ScalarVariable name="station[1].v" valueReference="401" causality="input" variability="continuous"
      description="Compression rate of station 1 along its strut axis, positive when the mounts close (TrackedVehicle station[1].v); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].v" valueReference="402" causality="input" variability="continuous"
      description="Compression rate of station 2 along its strut axis, positive when the mounts close (TrackedVehicle station[2].v); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].v" valueReference="403" causality="input" variability="continuous"
      description="Compression rate of station 3 along its strut axis, positive when the mounts close (TrackedVehicle station[3].v); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].v" valueReference="404" causality="input" variability="continuous"
      description="Compression rate of station 4 along its strut axis, positive when the mounts close (TrackedVehicle station[4].v); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].v" valueReference="405" causality="input" variability="continuous"
      description="Compression rate of station 5 along its strut axis, positive when the mounts close (TrackedVehicle station[5].v); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].v_mount" valueReference="406" causality="input" variability="continuous"
      description="Absolute vertical velocity of the hull at station 1's strut mount, up positive (TrackedVehicle station[1].v_mount); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].v_mount" valueReference="407" causality="input" variability="continuous"
      description="Absolute vertical velocity of the hull at station 2's strut mount, up positive (TrackedVehicle station[2].v_mount); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].v_mount" valueReference="408" causality="input" variability="continuous"
      description="Absolute vertical velocity of the hull at station 3's strut mount, up positive (TrackedVehicle station[3].v_mount); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].v_mount" valueReference="409" causality="input" variability="continuous"
      description="Absolute vertical velocity of the hull at station 4's strut mount, up positive (TrackedVehicle station[4].v_mount); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].v_mount" valueReference="410" causality="input" variability="continuous"
      description="Absolute vertical velocity of the hull at station 5's strut mount, up positive (TrackedVehicle station[5].v_mount); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[1].v" valueReference="411" causality="input" variability="continuous"
      description="Absolute vertical velocity of road wheel 1, up positive (TrackedVehicle wheel[1].v; groundhook and hybrid laws); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[2].v" valueReference="412" causality="input" variability="continuous"
      description="Absolute vertical velocity of road wheel 2, up positive (TrackedVehicle wheel[2].v; groundhook and hybrid laws); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[3].v" valueReference="413" causality="input" variability="continuous"
      description="Absolute vertical velocity of road wheel 3, up positive (TrackedVehicle wheel[3].v; groundhook and hybrid laws); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[4].v" valueReference="414" causality="input" variability="continuous"
      description="Absolute vertical velocity of road wheel 4, up positive (TrackedVehicle wheel[4].v; groundhook and hybrid laws); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[5].v" valueReference="415" causality="input" variability="continuous"
      description="Absolute vertical velocity of road wheel 5, up positive (TrackedVehicle wheel[5].v; groundhook and hybrid laws); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>

    <!-- Outputs (connect to TrackedVehicle) -->
    <ScalarVariable name="station[1].u_orifice" valueReference="501" causality="output" variability="continuous" initial="calculated"
      description="Orifice-area factor commanded to station 1 (TrackedVehicle station[1].u_orifice): effective orifice area u strut.A_o, in [u_min, u_max]; 1 when passive">
      <Real/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="station[1].v station[1].v_mount wheel[1].v" parameters="C_v alpha c_gnd c_sky mode u_min variant"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].u_orifice" valueReference="502" causality="output" variability="continuous" initial="calculated"
      description="Orifice-area factor commanded to station 2 (TrackedVehicle station[2].u_orifice): effective orifice area u strut.A_o, in [u_min, u_max]; 1 when passive">
      <Real/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="station[2].v station[2].v_mount wheel[2].v" parameters="C_v alpha c_gnd c_sky mode u_min variant"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].u_orifice" valueReference="503" causality="output" variability="continuous" initial="calculated"
      description="Orifice-area factor commanded to station 3 (TrackedVehicle station[3].u_orifice): effective orifice area u strut.A_o, in [u_min, u_max]; 1 when passive">
      <Real/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="station[3].v station[3].v_mount wheel[3].v" parameters="C_v alpha c_gnd c_sky mode u_min variant"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].u_orifice" valueReference="504" causality="output" variability="continuous" initial="calculated"
      description="Orifice-area factor commanded to station 4 (TrackedVehicle station[4].u_orifice): effective orifice area u strut.A_o, in [u_min, u_max]; 1 when passive">
      <Real/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="station[4].v station[4].v_mount wheel[4].v" parameters="C_v alpha c_gnd c_sky mode u_min variant"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].u_orifice" valueReference="505" causality="output" variability="continuous" initial="calculated"
      description="Orifice-area factor commanded to station 5 (TrackedVehicle station[5].u_orifice): effective orifice area u strut.A_o, in [u_min, u_max]; 1 when passive">
      <Real/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="station[5].v station[5].v_mount wheel[5].v" parameters="C_v alpha c_gnd c_sky mode u_min variant"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[1].F_request" valueReference="506" causality="output" variability="continuous" initial="calculated"
      description="Damping force the law requests at station 1 along the strut axis (0 when passive or when the law requests none)">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="station[1].v station[1].v_mount wheel[1].v" parameters="alpha c_gnd c_sky mode"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].F_request" valueReference="507" causality="output" variability="continuous" initial="calculated"
      description="Damping force the law requests at station 2 along the strut axis (0 when passive or when the law requests none)">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="station[2].v station[2].v_mount wheel[2].v" parameters="alpha c_gnd c_sky mode"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].F_request" valueReference="508" causality="output" variability="continuous" initial="calculated"
      description="Damping force the law requests at station 3 along the strut axis (0 when passive or when the law requests none)">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="station[3].v station[3].v_mount wheel[3].v" parameters="alpha c_gnd c_sky mode"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].F_request" valueReference="509" causality="output" variability="continuous" initial="calculated"
      description="Damping force the law requests at station 4 along the strut axis (0 when passive or when the law requests none)">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="station[4].v station[4].v_mount wheel[4].v" parameters="alpha c_gnd c_sky mode"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].F_request" valueReference="510" causality="output" variability="continuous" initial="calculated"
      description="Damping force the law requests at station 5 along the strut axis (0 when passive or when the law requests none)">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="station[5].v station[5].v_mount wheel[5].v" parameters="alpha c_gnd c_sky mode"/></Tool></Annotations>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
