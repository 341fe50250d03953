<?xml version="1.0" encoding="UTF-8"?>
<!--
  Hand-written FMI 2.0 model description of the road-profile generator: the single source of truth
  of this FMU's interface. build.rs validates it, adds the guid, generationTool and the derived
  ModelStructure, and generates the Rust tables from it. Do not write guid or ModelStructure here.
  Value references: 300-305 the drive and the contact points, 370-394 the terrain (the same as
  TrackedVehicle's), 401+ inputs, 501+ outputs. Contact points 1..5 (a fixed maximum of 5, the
  tracked vehicle's road wheels); unused points cost one profile evaluation each.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="RoadProfile"
  description="Road profile under up to five contact points trailing each other along the path (the terrain kinds of TrackedVehicle: semicircular bump, harmonic, ISO 8608 random, measured table), from the forward speed or the distance travelled; connects to TrackedVehicle's terrain inputs y_R[i]"
  author="hydropneumatic contributors"
  version="0.1.0"
  license="MIT"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="RoadProfile"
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
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="mm/s" factor="1000"/><DisplayUnit name="km/h" factor="3.6"/></Unit>
    <Unit name="m3"><BaseUnit m="3"/><DisplayUnit name="l" factor="1000"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="1/m"><BaseUnit m="-1"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="XSource" description="Where the distance travelled comes from">
      <Enumeration>
        <Item name="speed" value="1" description="Integrated from the input v_x (linear over a communication step)"/>
        <Item name="distance" value="2" description="The input x (linear over a communication step)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Interpolation" description="Interpolation of a measured road profile">
      <Enumeration>
        <Item name="linear" value="1" description="Linear between the points (slope steps at the points)"/>
        <Item name="spline" value="2" description="Natural cubic spline (continuous slope and curvature, zero curvature at the ends)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TerrainKind" description="Terrain under the contact points">
      <Enumeration>
        <Item name="input" value="1" description="Not available here (the vehicle code for terrain from outside, as from this FMU): refused at initialization"/>
        <Item name="bump" value="2" description="Semicircular bump of radius terrain.r_B, each point at its own offset (Ch. 6.4, note N18)"/>
        <Item name="harmonic" value="3" description="y_R = terrain.Y sin(2 pi terrain.f (t - t_start)) in phase at all points, from rest (Ch. 6.3, note N19)"/>
        <Item name="random" value="4" description="ISO 8608 random profile of class terrain.iso_class (or terrain.Gd_n0, terrain.w) over terrain.n_min..terrain.n_max from terrain.seed, each point at its own offset (docs/terrain-and-ride.md)"/>
        <Item name="table" value="5" description="Measured profile from the two-column file terrain.file (distance m, elevation m; a path or a file in the FMU's resources/), interpolated as terrain.interpolation, each point at its own offset (docs/terrain-and-ride.md)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Errors: invalid parameters or inputs, illegal call sequences"/>
    <Category name="logStatusWarning" description="Warnings: suspicious but legal settings"/>
    <Category name="logEvents" description="Noteworthy moments of a run"/>
    <Category name="logAll" description="Every message, including verbose diagnostics of each call"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="10" tolerance="1e-6" stepSize="0.001"/>

  <ModelVariables>
    <ScalarVariable name="x_source" valueReference="300" causality="parameter" variability="fixed"
      description="Where the distance travelled x comes from: speed (integrated from v_x, default) or distance (the input x); codes: speed = 1, distance = 2">
      <Integer start="1" min="1" max="2"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="XSource"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="offset[1]" valueReference="301" causality="parameter" variability="fixed"
      description="How far contact point 1 trails the reference point along the path: it sees the profile at x_start + x - offset[1] (default: the thesis vehicle's road wheel 1, station[1].L - station[1].L)">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="offset[2]" valueReference="302" causality="parameter" variability="fixed"
      description="How far contact point 2 trails the reference point along the path: it sees the profile at x_start + x - offset[2] (default: the thesis vehicle's road wheel 2, station[2].L - station[1].L)">
      <Real unit="m" start="0.666"/>
    </ScalarVariable>
    <ScalarVariable name="offset[3]" valueReference="303" causality="parameter" variability="fixed"
      description="How far contact point 3 trails the reference point along the path: it sees the profile at x_start + x - offset[3] (default: the thesis vehicle's road wheel 3, station[3].L - station[1].L)">
      <Real unit="m" start="1.3330000000000002"/>
    </ScalarVariable>
    <ScalarVariable name="offset[4]" valueReference="304" causality="parameter" variability="fixed"
      description="How far contact point 4 trails the reference point along the path: it sees the profile at x_start + x - offset[4] (default: the thesis vehicle's road wheel 4, station[4].L - station[1].L)">
      <Real unit="m" start="2.0"/>
    </ScalarVariable>
    <ScalarVariable name="offset[5]" valueReference="305" causality="parameter" variability="fixed"
      description="How far contact point 5 trails the reference point along the path: it sees the profile at x_start + x - offset[5] (default: the thesis vehicle's road wheel 5, station[5].L - station[1].L)">
      <Real unit="m" start="2.667"/>
    </ScalarVariable>
    <!-- Terrain (Ch. 6.3, 6.4; note N18, N19) -->
    <ScalarVariable name="terrain.kind" valueReference="370" causality="parameter" variability="fixed"
      description="Terrain under the points: bump (semicircle), harmonic (in phase at all points) or random (ISO 8608, default) or table (a measured profile from terrain.file), each point at its own offset; input (1) is refused; codes: input = 1, bump = 2, harmonic = 3, random = 4, table = 5">
      <Integer start="4" min="1" max="5"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="TerrainKind"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="terrain.r_B" valueReference="371" causality="parameter" variability="fixed"
      description="r_B: radius (and height) of the semicircular bump (Ch. 6.4: 0.2032 m or 0.3048 m)">
      <Real unit="m" displayUnit="mm" start="0.2032" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.x_o" valueReference="372" causality="parameter" variability="fixed"
      description="x_o: distance from point 1 to the bump centre at the start time (note N18)">
      <Real unit="m" start="2.5"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.Y" valueReference="373" causality="parameter" variability="fixed"
      description="Y: amplitude of the harmonic terrain (note N19)">
      <Real unit="m" displayUnit="mm" start="0.025"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.f" valueReference="374" causality="parameter" variability="fixed"
      description="f: frequency of the harmonic terrain (note N19)">
      <Real unit="Hz" start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.iso_class" valueReference="375" causality="parameter" variability="fixed"
      description="ISO 8608 class of the random terrain, 1..8 for A..H (geometric-mean G_d(n0) 16e-6 m3 for A, x4 per class up to 262144e-6 m3 for H); 0: use terrain.Gd_n0 and terrain.w">
      <Integer start="4" min="0" max="8"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.Gd_n0" valueReference="376" causality="parameter" variability="fixed"
      description="G_d(n0): displacement PSD of the random terrain at n0 = 0.1 cycles/m (ISO 8608), used when terrain.iso_class = 0">
      <Real unit="m3" start="0.001024" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.w" valueReference="377" causality="parameter" variability="fixed"
      description="w: waviness, G_d(n) = G_d(n0) (n/n0)^-w (ISO 8608), used when terrain.iso_class = 0 (a class uses w = 2)">
      <Real start="2"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.n_min" valueReference="378" causality="parameter" variability="fixed"
      description="n_min: lowest spatial frequency of the random terrain (ISO 8608 band 0.011..2.83 cycles/m)">
      <Real unit="1/m" start="0.011" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.n_max" valueReference="379" causality="parameter" variability="fixed"
      description="n_max: highest spatial frequency of the random terrain, &gt; terrain.n_min (ISO 8608 band 0.011..2.83 cycles/m)">
      <Real unit="1/m" start="2.83" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.seed" valueReference="390" causality="parameter" variability="fixed"
      description="Seed of the random terrain's phases and frequencies (ChaCha20): the same seed gives the same profile bit for bit on every platform">
      <Integer start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.n_harmonics" valueReference="392" causality="parameter" variability="fixed"
      description="Number of harmonics of the random terrain, one per equal log-width bin of the band (256: 32 per octave over the default band; the cost of a right-hand side grows with it)">
      <Integer start="256" min="1" max="4096"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.l_contact" valueReference="393" causality="parameter" variability="fixed"
      description="Length over which a point's contact averages the random profile (the track's bridging of short wavelengths: amplitude x sinc(n l_contact)); 0: point contact">
      <Real unit="m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.x_start" valueReference="394" causality="parameter" variability="fixed"
      description="Profile distance under point 1 at the start time (random and table terrain): point i is at x_start + x - offset[i], x the distance travelled">
      <Real unit="m" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.file" valueReference="391" causality="parameter" variability="fixed"
      description="Measured road profile of terrain.kind = table: a two-column text file (distance m, elevation m; commas or whitespace, # comments, distances increasing), an absolute path, or a file name looked up in the FMU's resources/ folder first, then in the working directory">
      <String start=""/>
    </ScalarVariable>
    <ScalarVariable name="terrain.interpolation" valueReference="395" causality="parameter" variability="fixed"
      description="Interpolation of terrain.file: linear or spline (natural cubic); codes: linear = 1, spline = 2">
      <Integer start="1" min="1" max="2"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="Interpolation"/></Tool></Annotations>
    </ScalarVariable>
    <!-- Inputs -->
    <ScalarVariable name="v_x" valueReference="401" causality="input" variability="continuous"
      description="Forward speed, integrated to the distance travelled when x_source = speed; range [-30, 30] m/s (108 km/h)">
      <Real unit="m/s" displayUnit="km/h" start="10" min="-30" max="30"/>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="402" causality="input" variability="continuous"
      description="Distance travelled by the reference point, used when x_source = distance; range [-1e6, 1e6] m (1000 km)">
      <Real unit="m" start="0" min="-1e6" max="1e6"/>
    </ScalarVariable>
    <!-- Outputs -->
    <ScalarVariable name="y_R[1]" valueReference="501" causality="output" variability="continuous" initial="calculated"
      description="Terrain elevation at contact point 1 (connects to TrackedVehicle's input y_R[1]; its output derivative is the rate at the current speed)">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="x" parameters="offset[1] terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start x_source"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="y_R[2]" valueReference="502" causality="output" variability="continuous" initial="calculated"
      description="Terrain elevation at contact point 2 (connects to TrackedVehicle's input y_R[2]; its output derivative is the rate at the current speed)">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="x" parameters="offset[2] terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start x_source"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="y_R[3]" valueReference="503" causality="output" variability="continuous" initial="calculated"
      description="Terrain elevation at contact point 3 (connects to TrackedVehicle's input y_R[3]; its output derivative is the rate at the current speed)">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="x" parameters="offset[3] terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start x_source"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="y_R[4]" valueReference="504" causality="output" variability="continuous" initial="calculated"
      description="Terrain elevation at contact point 4 (connects to TrackedVehicle's input y_R[4]; its output derivative is the rate at the current speed)">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="x" parameters="offset[4] terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start x_source"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="y_R[5]" valueReference="505" causality="output" variability="continuous" initial="calculated"
      description="Terrain elevation at contact point 5 (connects to TrackedVehicle's input y_R[5]; its output derivative is the rate at the current speed)">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="x" parameters="offset[5] terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start x_source"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="dy_R[1]" valueReference="511" causality="output" variability="continuous" initial="calculated"
      description="Slope dy/dx of the terrain at contact point 1 (0 for the harmonic terrain, a function of time, not of the distance)">
      <Real/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="x" parameters="offset[1] terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start x_source"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="dy_R[2]" valueReference="512" causality="output" variability="continuous" initial="calculated"
      description="Slope dy/dx of the terrain at contact point 2 (0 for the harmonic terrain, a function of time, not of the distance)">
      <Real/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="x" parameters="offset[2] terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start x_source"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="dy_R[3]" valueReference="513" causality="output" variability="continuous" initial="calculated"
      description="Slope dy/dx of the terrain at contact point 3 (0 for the harmonic terrain, a function of time, not of the distance)">
      <Real/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="x" parameters="offset[3] terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start x_source"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="dy_R[4]" valueReference="514" causality="output" variability="continuous" initial="calculated"
      description="Slope dy/dx of the terrain at contact point 4 (0 for the harmonic terrain, a function of time, not of the distance)">
      <Real/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="x" parameters="offset[4] terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start x_source"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="dy_R[5]" valueReference="515" causality="output" variability="continuous" initial="calculated"
      description="Slope dy/dx of the terrain at contact point 5 (0 for the harmonic terrain, a function of time, not of the distance)">
      <Real/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="x" parameters="offset[5] terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start x_source"/></Tool></Annotations>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
