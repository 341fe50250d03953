<?xml version="1.0" encoding="UTF-8"?>
<!--
  Hand-written FMI 2.0 model description of the 7-DOF pitch-plane tracked vehicle (F. R. Joo,
  Ch. 4, 6, App. A): the single source of truth of this FMU's interface. build.rs validates it,
  adds the guid, generationTool and the derived ModelStructure, and generates the Rust tables
  from it. Do not write guid or ModelStructure here.
  Value references: 1-23 strut parameters (shared with the strut FMUs, plus strut.sizing),
  30-32 solver parameters, 301+ vehicle parameters, 401+ inputs, 501+ outputs,
  601+ calculated parameters, 700+ ride metrics. Station and wheel indices run 1 (front) to 5 (rear).
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="TrackedVehicle"
  description="Tracked vehicle ride model (F. R. Joo, Ch. 4, 6, App. A): hull bounce and pitch and five road-wheel bounces, trailing arms with torsion bars and arm stops, dampers or hydropneumatic struts along the shock axes, track and pad elasticity, terrain under each wheel at its own position"
  author="hydropneumatic contributors"
  version="0.1.0"
  license="MIT"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="TrackedVehicle"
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
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/><DisplayUnit name="g" factor="0.1019367991845056"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/><DisplayUnit name="deg/s" factor="57.29577951308232"/></Unit>
    <Unit name="rad/s2"><BaseUnit s="-2" rad="1"/><DisplayUnit name="deg/s2" factor="57.29577951308232"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="kg.m2"><BaseUnit kg="1" m="2"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/><DisplayUnit name="kN" factor="0.001"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/><DisplayUnit name="kN/m" factor="0.001"/></Unit>
    <Unit name="N.s/m"><BaseUnit kg="1" s="-1"/><DisplayUnit name="kN.s/m" factor="0.001"/></Unit>
    <Unit name="N.m/rad"><BaseUnit kg="1" m="2" s="-2" rad="-1"/><DisplayUnit name="kN.m/rad" factor="0.001"/></Unit>
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/><DisplayUnit name="bar" factor="1e-5"/><DisplayUnit name="MPa" factor="1e-6"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/><DisplayUnit name="cm2" factor="10000"/><DisplayUnit name="mm2" factor="1000000"/></Unit>
    <Unit name="m3"><BaseUnit m="3"/><DisplayUnit name="l" factor="1000"/></Unit>
    <Unit name="m3/s"><BaseUnit m="3" s="-1"/><DisplayUnit name="l/min" factor="60000"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="s"><BaseUnit s="1"/><DisplayUnit name="ms" factor="1000"/></Unit>
    <Unit name="1/m"><BaseUnit m="-1"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="StationKind" description="Suspension element at a trailing-arm station">
      <Enumeration>
        <Item name="torsion_bar" value="1" description="Torsion bar with elastic arm stops only (Table 4.2, note N14)"/>
        <Item name="torsion_bar_damper" value="2" description="Torsion bar with arm stops and the piecewise-linear damper along the shock axis (Fig. 4.3, note N15)"/>
        <Item name="hydropneumatic" value="3" description="Hydropneumatic strut along the shock axis, replacing torsion bar, arm stops and damper (Ch. 2, note N16)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="TerrainKind" description="Terrain under the road wheels">
      <Enumeration>
        <Item name="input" value="1" description="Elevation under each wheel from the inputs y_R[1]..y_R[5]"/>
        <Item name="bump" value="2" description="Semicircular bump of radius terrain.r_B, each wheel at its own position (Ch. 6.4, note N18)"/>
        <Item name="harmonic" value="3" description="y_R = terrain.Y sin(2 pi terrain.f (t - t_start)) in phase at all wheels, from rest (Ch. 6.3, note N19)"/>
        <Item name="random" value="4" description="ISO 8608 random profile of class terrain.iso_class (or terrain.Gd_n0, terrain.w) over terrain.n_min..terrain.n_max from terrain.seed, each wheel at its own position (docs/terrain-and-ride.md)"/>
        <Item name="table" value="5" description="Measured profile from the two-column file terrain.file (distance m, elevation m; a path or a file in the FMU's resources/), interpolated as terrain.interpolation, each wheel at its own position (docs/terrain-and-ride.md)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Interpolation" description="Interpolation of a measured road profile">
      <Enumeration>
        <Item name="linear" value="1" description="Linear between the points (slope steps at the points)"/>
        <Item name="spline" value="2" description="Natural cubic spline (continuous slope and curvature, zero curvature at the ends)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="Fluid" description="Hydraulic fluid model">
      <Enumeration>
        <Item name="incompressible" value="1" description="Incompressible fluid, floating piston folded into the mass (eqs. 2.25-2.38)"/>
        <Item name="compressible" value="2" description="Compressible fluid with bulk modulus beta, two chamber pressures (eqs. 2.40-2.49)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="SolverMethod" description="Internal integrator">
      <Enumeration>
        <Item name="adaptive" value="1" description="Error-controlled integrator, relative tolerance from the experiment"/>
        <Item name="rk4" value="2" description="Fixed-step classical Runge-Kutta of order 4 with step solver.h_rk4 (the thesis's method)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="StrutSizing" description="How the static gas state of a hydropneumatic station is sized (note N17)">
      <Enumeration>
        <Item name="equilibrium" value="1" description="Static strut force W/G = 19,896.6 N from exact virtual work (W = M_h g/5), P3phi = 1.7594 MPa"/>
        <Item name="thesis_A5" value="2" description="Static strut force W (R/r_s) cos(theta_o) = 9,023 N as printed in eq. A.5, P3phi = 0.8532 MPa"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Errors: invalid parameters or inputs, illegal call sequences, failed steps"/>
    <Category name="logStatusWarning" description="Warnings: suspicious but legal designs, results outside the model's validity (arm rotations beyond the small-angle range, cavitation)"/>
    <Category name="logEvents" description="Noteworthy moments of a run: a wheel reaching a bump edge, a warning condition cleared"/>
    <Category name="logAll" description="Every message, including verbose diagnostics of each call"/>
  </LogCategories>

  <DefaultExperiment startTime="0" stopTime="5" tolerance="1e-6" stepSize="0.001"/>

  <ModelVariables>
    <!-- Strut parameters of hydropneumatic stations (Table 4.2, note N2-N5, N16, N17) -->
    <ScalarVariable name="strut.A_p" valueReference="1" causality="parameter" variability="fixed"
      description="A_p: cross-sectional area of the main piston (eqs. 2.1, 2.21; Table 4.2)">
      <Real unit="m2" displayUnit="cm2" start="0.012" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.alpha" valueReference="2" causality="parameter" variability="fixed"
      description="alpha = A_p/A_fp: ratio of main to floating piston area (eq. 2.25; Table 4.2)">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.M_fp" valueReference="3" causality="parameter" variability="fixed"
      description="M_fp: floating piston mass (eqs. 2.26, 2.41); not in Table 4.2, 0 by default (note N16); the compressible model needs M_fp &gt; 0">
      <Real unit="kg" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.rho" valueReference="4" causality="parameter" variability="fixed"
      description="rho: hydraulic fluid density (eqs. 2.20, 2.42; Table 4.2)">
      <Real unit="kg/m3" start="797.68" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.n_orifices" valueReference="5" causality="parameter" variability="fixed"
      description="n: number of orifices in the damper plate (eqs. 2.20, 2.42; Table 4.2)">
      <Integer start="4" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="strut.C_d" valueReference="6" causality="parameter" variability="fixed"
      description="C_d: orifice discharge coefficient, in (0, 1] (eqs. 2.20, 2.42; Table 4.2)">
      <Real start="0.8" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="strut.A_o" valueReference="7" causality="parameter" variability="fixed"
      description="A_o: area of one orifice (eqs. 2.20, 2.42; Table 4.2)">
      <Real unit="m2" displayUnit="mm2" start="3.17e-5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.F_f" valueReference="8" causality="parameter" variability="fixed"
      description="F_f: Coulomb seal friction of the main piston (eqs. 2.16, 2.17; Table 4.2)">
      <Real unit="N" start="444.8" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.F_cf" valueReference="9" causality="parameter" variability="fixed"
      description="F_cf: Coulomb seal friction of the floating piston, same law as F_f (eq. 2.26; not in Table 4.2, note N3)">
      <Real unit="N" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.dv_p" valueReference="10" causality="parameter" variability="fixed"
      description="delta v_p: half-width of the viscous band of the friction law (eq. 2.17; Table 4.2)">
      <Real unit="m/s" start="0.001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.P_g1" valueReference="11" causality="parameter" variability="fixed"
      description="P_g1: gas precharge pressure, absolute (eqs. 2.7, 2.30; Table 4.2)">
      <Real unit="Pa" displayUnit="bar" start="850000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.V_g1" valueReference="12" causality="parameter" variability="fixed"
      description="V_g1: gas volume at the precharge pressure (eqs. 2.7, 2.30; Table 4.2)">
      <Real unit="m3" displayUnit="l" start="0.001401" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.gamma" valueReference="13" causality="parameter" variability="fixed"
      description="gamma: polytropic exponent of the gas, 1 isothermal to 1.4 adiabatic (eqs. 2.7, 2.30; Table 4.2)">
      <Real start="1.4" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="strut.P_at" valueReference="14" causality="parameter" variability="fixed"
      description="P_at: atmospheric pressure, absolute (eqs. 2.5, 2.26)">
      <Real unit="Pa" displayUnit="bar" start="101300" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.K_s" valueReference="15" causality="parameter" variability="fixed"
      description="K_s: stiffness of the strut's elastic bump stops (eq. 2.18; not in Table 4.2, Chapter 2 value, note N16)">
      <Real unit="N/m" displayUnit="kN/m" start="3e7" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.d_1" valueReference="16" causality="parameter" variability="fixed"
      description="d_1: compression travel from static equilibrium before the strut's compression stop engages (eq. 2.18; note N2, N16)">
      <Real unit="m" displayUnit="mm" start="0.1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.d_2" valueReference="17" causality="parameter" variability="fixed"
      description="d_2: extension travel from static equilibrium before the strut's extension stop engages (eq. 2.18; note N2, N16)">
      <Real unit="m" displayUnit="mm" start="0.1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.fluid" valueReference="18" causality="parameter" variability="fixed"
      description="Hydraulic fluid model: incompressible (eqs. 2.25-2.38, default, note N16) or compressible with bulk modulus beta (eqs. 2.40-2.49); codes: incompressible = 1, compressible = 2">
      <Integer start="1" min="1" max="2"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="Fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.beta" valueReference="19" causality="parameter" variability="fixed"
      description="beta: bulk modulus of the hydraulic fluid, compressible model only (eqs. 2.43-2.49)">
      <Real unit="Pa" displayUnit="MPa" start="1.374e9" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.V_1" valueReference="20" causality="parameter" variability="fixed"
      description="V_1phi: static fluid volume of chamber I, compressible model only (eq. 2.45; note N4 rule, twice the volume swept from static to a stop for A_p = 0.012 m2)">
      <Real unit="m3" displayUnit="l" start="0.0024" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.V_2" valueReference="21" causality="parameter" variability="fixed"
      description="V_2phi: static fluid volume of chamber II, compressible model only (eq. 2.48; note N4 rule, twice the volume swept from static to a stop for A_p = 0.012 m2)">
      <Real unit="m3" displayUnit="l" start="0.0024" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.dp_laminar" valueReference="22" causality="parameter" variability="fixed"
      description="Delta p_t: pressure difference below which the orifice flow of eq. 2.42 is made linear, continuous at the threshold (compressible model; note N5)">
      <Real unit="Pa" start="10" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.sizing" valueReference="23" causality="parameter" variability="fixed"
      description="Static sizing of the struts (note N17): equilibrium (F_static = W/G = 19,896.6 N, default) or thesis_A5 (F_static = 9,023 N as printed in eq. A.5); codes: equilibrium = 1, thesis_A5 = 2">
      <Integer start="1" min="1" max="2"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="StrutSizing"/></Tool></Annotations>
    </ScalarVariable>

    <!-- Solver parameters -->
    <ScalarVariable name="solver.method" valueReference="30" causality="parameter" variability="fixed"
      description="Internal integrator: adaptive (error-controlled, tolerance from the experiment) or rk4 (fixed step solver.h_rk4); codes: adaptive = 1, rk4 = 2">
      <Integer start="1" min="1" max="2"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="SolverMethod"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="solver.h_rk4" valueReference="31" causality="parameter" variability="fixed"
      description="Internal step of the fixed-step RK4 integrator (solver.method = rk4); the last step before a communication point or a bump edge is shortened to land on it">
      <Real unit="s" displayUnit="ms" start="1e-4" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.h_max" valueReference="32" causality="parameter" variability="fixed"
      description="Largest internal step of the adaptive integrator (solver.method = adaptive)">
      <Real unit="s" displayUnit="ms" start="0.01" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_evaluations" valueReference="33" causality="parameter" variability="fixed"
      description="Work budget of one fmi2DoStep: at most this many evaluations of the model's right-hand side (an RK4 step counts 4, a Dormand-Prince step 6, a Rosenbrock step 6 plus N + 2 for a new Jacobian). A step needing more is refused with fmi2Discard and a message saying why (see docs/fmi-layer.md); the default bounds a call to about 0.1 s of work">
      <Integer start="20000" min="1"/>
    </ScalarVariable>

    <!-- Hull (Table 4.1) -->
    <ScalarVariable name="hull.M_h" valueReference="301" causality="parameter" variability="fixed"
      description="M_h: hull (sprung) mass (Table 4.1)">
      <Real unit="kg" start="8869" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="hull.J_h" valueReference="302" causality="parameter" variability="fixed"
      description="J_h: hull pitch moment of inertia about its c.g. (Table 4.1)">
      <Real unit="kg.m2" start="18437" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="hull.L_cg" valueReference="303" causality="parameter" variability="fixed"
      description="L_cg: horizontal distance from the origin (front, sprocket end) to the hull c.g., rearward positive (Table 4.1, note N12)">
      <Real unit="m" start="1.939"/>
    </ScalarVariable>
    <ScalarVariable name="hull.H_cg" valueReference="304" causality="parameter" variability="fixed"
      description="H_cg: height of the hull c.g. above the trailing-arm pivots (Table 4.1, note N12)">
      <Real unit="m" start="0.606"/>
    </ScalarVariable>
    <ScalarVariable name="hull.H_s" valueReference="305" causality="parameter" variability="fixed"
      description="H_s: height of the shock-absorber hull mounts B_i above the trailing-arm pivots (Table 4.1)">
      <Real unit="m" start="0.1"/>
    </ScalarVariable>
    <!-- Stations and wheels (Table 4.1, 4.2) -->
    <ScalarVariable name="station[1].L" valueReference="310" causality="parameter" variability="fixed"
      description="L_1: horizontal distance from the origin to trailing-arm pivot 1, rearward positive (Table 4.1)">
      <Real unit="m" start="0.362"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].L" valueReference="311" causality="parameter" variability="fixed"
      description="L_2: horizontal distance from the origin to trailing-arm pivot 2, rearward positive (Table 4.1)">
      <Real unit="m" start="1.028"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].L" valueReference="312" causality="parameter" variability="fixed"
      description="L_3: horizontal distance from the origin to trailing-arm pivot 3, rearward positive (Table 4.1)">
      <Real unit="m" start="1.695"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].L" valueReference="313" causality="parameter" variability="fixed"
      description="L_4: horizontal distance from the origin to trailing-arm pivot 4, rearward positive (Table 4.1)">
      <Real unit="m" start="2.362"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].L" valueReference="314" causality="parameter" variability="fixed"
      description="L_5: horizontal distance from the origin to trailing-arm pivot 5, rearward positive (Table 4.1)">
      <Real unit="m" start="3.029"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].L_s" valueReference="315" causality="parameter" variability="fixed"
      description="L_s1: horizontal distance from the origin to shock-absorber hull mount B_1 (Table 4.1)">
      <Real unit="m" start="0.891"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].L_s" valueReference="316" causality="parameter" variability="fixed"
      description="L_s2: horizontal distance from the origin to shock-absorber hull mount B_2 (Table 4.1)">
      <Real unit="m" start="1.557"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].L_s" valueReference="317" causality="parameter" variability="fixed"
      description="L_s3: horizontal distance from the origin to shock-absorber hull mount B_3 (Table 4.1)">
      <Real unit="m" start="2.224"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].L_s" valueReference="318" causality="parameter" variability="fixed"
      description="L_s4: horizontal distance from the origin to shock-absorber hull mount B_4 (Table 4.1)">
      <Real unit="m" start="2.891"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].L_s" valueReference="319" causality="parameter" variability="fixed"
      description="L_s5: horizontal distance from the origin to shock-absorber hull mount B_5 (Table 4.1)">
      <Real unit="m" start="3.558"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].kind" valueReference="320" causality="parameter" variability="fixed"
      description="Suspension element at station 1: torsion_bar, torsion_bar_damper or hydropneumatic (the thesis's conventional vehicle 2,1,1,1,2; its hydropneumatic vehicle 3,1,1,1,3); codes: torsion_bar = 1, torsion_bar_damper = 2, hydropneumatic = 3">
      <Integer start="2" min="1" max="3"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="StationKind"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].kind" valueReference="321" causality="parameter" variability="fixed"
      description="Suspension element at station 2: torsion_bar, torsion_bar_damper or hydropneumatic (the thesis's conventional vehicle 2,1,1,1,2; its hydropneumatic vehicle 3,1,1,1,3); codes: torsion_bar = 1, torsion_bar_damper = 2, hydropneumatic = 3">
      <Integer start="1" min="1" max="3"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="StationKind"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].kind" valueReference="322" causality="parameter" variability="fixed"
      description="Suspension element at station 3: torsion_bar, torsion_bar_damper or hydropneumatic (the thesis's conventional vehicle 2,1,1,1,2; its hydropneumatic vehicle 3,1,1,1,3); codes: torsion_bar = 1, torsion_bar_damper = 2, hydropneumatic = 3">
      <Integer start="1" min="1" max="3"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="StationKind"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].kind" valueReference="323" causality="parameter" variability="fixed"
      description="Suspension element at station 4: torsion_bar, torsion_bar_damper or hydropneumatic (the thesis's conventional vehicle 2,1,1,1,2; its hydropneumatic vehicle 3,1,1,1,3); codes: torsion_bar = 1, torsion_bar_damper = 2, hydropneumatic = 3">
      <Integer start="1" min="1" max="3"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="StationKind"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].kind" valueReference="324" causality="parameter" variability="fixed"
      description="Suspension element at station 5: torsion_bar, torsion_bar_damper or hydropneumatic (the thesis's conventional vehicle 2,1,1,1,2; its hydropneumatic vehicle 3,1,1,1,3); codes: torsion_bar = 1, torsion_bar_damper = 2, hydropneumatic = 3">
      <Integer start="2" min="1" max="3"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="StationKind"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[1].m_w" valueReference="325" causality="parameter" variability="fixed"
      description="m_w1: mass of road wheel 1 (Table 4.1)">
      <Real unit="kg" start="227" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[2].m_w" valueReference="326" causality="parameter" variability="fixed"
      description="m_w2: mass of road wheel 2 (Table 4.1)">
      <Real unit="kg" start="227" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[3].m_w" valueReference="327" causality="parameter" variability="fixed"
      description="m_w3: mass of road wheel 3 (Table 4.1)">
      <Real unit="kg" start="227" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[4].m_w" valueReference="328" causality="parameter" variability="fixed"
      description="m_w4: mass of road wheel 4 (Table 4.1)">
      <Real unit="kg" start="227" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[5].m_w" valueReference="329" causality="parameter" variability="fixed"
      description="m_w5: mass of road wheel 5 (Table 4.1)">
      <Real unit="kg" start="227" min="0"/>
    </ScalarVariable>
    <!-- Trailing arm (Table 4.1) -->
    <ScalarVariable name="arm.R" valueReference="340" causality="parameter" variability="fixed"
      description="R: trailing-arm length, pivot to wheel centre (Table 4.1)">
      <Real unit="m" start="0.3175" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="arm.r_s" valueReference="341" causality="parameter" variability="fixed"
      description="r_s: distance from the trailing-arm pivot to the shock mount A_i (Table 4.1)">
      <Real unit="m" start="0.264" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="arm.theta_o" valueReference="342" causality="parameter" variability="fixed"
      description="theta_o: inclination below horizontal of the line from the pivot to the shock mount A_i (Table 4.1)">
      <Real unit="rad" displayUnit="deg" start="1.125"/>
    </ScalarVariable>
    <ScalarVariable name="arm.lambda" valueReference="343" causality="parameter" variability="fixed"
      description="lambda: inclination of the shock-absorber axis to the horizontal (Table 4.1)">
      <Real unit="rad" displayUnit="deg" start="0.698"/>
    </ScalarVariable>
    <ScalarVariable name="arm.zeta" valueReference="344" causality="parameter" variability="fixed"
      description="zeta: angle between the trailing-arm axis and the line from the pivot to A_i; the arm axis is theta_o - zeta below horizontal (Table 4.1)">
      <Real unit="rad" displayUnit="deg" start="0.724"/>
    </ScalarVariable>
    <!-- Track (Table 4.1, 4.3) -->
    <ScalarVariable name="track.L_sp" valueReference="350" causality="parameter" variability="fixed"
      description="L_sp: horizontal distance from the hull c.g. forward to the sprocket (Table 4.1, eq. A.18)">
      <Real unit="m" start="1.939"/>
    </ScalarVariable>
    <ScalarVariable name="track.L_ID" valueReference="351" causality="parameter" variability="fixed"
      description="L_ID: horizontal distance from the hull c.g. rearward to the idler (Table 4.1, eq. A.18)">
      <Real unit="m" start="2.037"/>
    </ScalarVariable>
    <ScalarVariable name="track.K_w" valueReference="352" causality="parameter" variability="fixed"
      description="K_w: road-wheel tire stiffness, in series with the track pad (eq. 4.8; Table 4.3)">
      <Real unit="N/m" displayUnit="kN/m" start="1225800" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="track.K_p" valueReference="353" causality="parameter" variability="fixed"
      description="K_p: track-pad stiffness, in series with the tire (eq. 4.8; Table 4.3)">
      <Real unit="N/m" displayUnit="kN/m" start="3e6" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="track.mu_s" valueReference="354" causality="parameter" variability="fixed"
      description="mu_s: equivalent stiffness of the leading track portion, sprocket to wheel 1 (eq. A.17; Table 4.3)">
      <Real unit="N/m" displayUnit="kN/m" start="210150" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="track.mu_w" valueReference="355" causality="parameter" variability="fixed"
      description="mu_w: equivalent stiffness of the track portion between adjacent road wheels (eq. A.17; Table 4.3)">
      <Real unit="N/m" displayUnit="kN/m" start="131344" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="track.mu_ID" valueReference="356" causality="parameter" variability="fixed"
      description="mu_ID: equivalent stiffness of the trailing track portion, wheel 5 to idler (eq. A.17; Table 4.3)">
      <Real unit="N/m" displayUnit="kN/m" start="103245" min="0"/>
    </ScalarVariable>
    <!-- Torsion bars and dampers (Table 4.2) -->
    <ScalarVariable name="torsion_bar.K_t" valueReference="360" causality="parameter" variability="fixed"
      description="K_t: torsion-bar rate within +-theta_b of static (Table 4.2, note N14)">
      <Real unit="N.m/rad" displayUnit="kN.m/rad" start="19768" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="torsion_bar.K_t_stop" valueReference="361" causality="parameter" variability="fixed"
      description="K_t_stop: total torsional rate with the arm on its elastic stop, beyond +-theta_b (Table 4.2, eq. 4.9, note N14)">
      <Real unit="N.m/rad" displayUnit="kN.m/rad" start="300000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="torsion_bar.theta_b" valueReference="362" causality="parameter" variability="fixed"
      description="theta_b: twist from static before the arm reaches its stop (Table 4.2, note N14)">
      <Real unit="rad" displayUnit="deg" start="0.401" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.C_bleed_compression" valueReference="363" causality="parameter" variability="fixed"
      description="Damper slope in compression below the break velocity, bleed control (Fig. 4.3, Table 4.2, note N15)">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="45000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.C_bleed_extension" valueReference="364" causality="parameter" variability="fixed"
      description="Damper slope in extension below the break velocity, bleed control (Fig. 4.3, Table 4.2, note N15)">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="45000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.C_blowoff_compression" valueReference="365" causality="parameter" variability="fixed"
      description="Damper slope in compression above the break velocity, blow-off control (Fig. 4.3, Table 4.2, note N15)">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="10200" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.C_blowoff_extension" valueReference="366" causality="parameter" variability="fixed"
      description="Damper slope in extension above the break velocity, blow-off control (Fig. 4.3, Table 4.2, note N15)">
      <Real unit="N.s/m" displayUnit="kN.s/m" start="8300" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="damper.v_break" valueReference="367" causality="parameter" variability="fixed"
      description="v_p: break velocity between bleed and blow-off control, the characteristic continuous there (Table 4.2, note N15)">
      <Real unit="m/s" start="0.4064" min="0"/>
    </ScalarVariable>
    <!-- Terrain (Ch. 6.3, 6.4; note N18, N19) -->
    <ScalarVariable name="terrain.kind" valueReference="370" causality="parameter" variability="fixed"
      description="Terrain under the wheels: input (y_R[i] inputs), bump (semicircle, default), harmonic (in phase at all wheels) or random (ISO 8608) or table (a measured profile from terrain.file), each wheel at its own position; codes: input = 1, bump = 2, harmonic = 3, random = 4, table = 5">
      <Integer start="2" min="1" max="5"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="TerrainKind"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="terrain.r_B" valueReference="371" causality="parameter" variability="fixed"
      description="r_B: radius (and height) of the semicircular bump (Ch. 6.4: 0.2032 m or 0.3048 m)">
      <Real unit="m" displayUnit="mm" start="0.2032" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.x_o" valueReference="372" causality="parameter" variability="fixed"
      description="x_o: distance from wheel 1's contact point to the bump centre at the start time (note N18)">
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
    <ScalarVariable name="terrain.t_ramp" valueReference="710" causality="parameter" variability="fixed"
      description="t_ramp: rise time of the harmonic terrain's amplitude, y_R = terrain.Y w sin(2 pi terrain.f (t - t_start)) with the raised-cosine envelope w = (1 - cos(pi (t - t_start) / t_ramp)) / 2 until t_start + t_ramp, 1 after (a slow rise leaves the lightly damped wheel modes unexcited, docs/vehicle-model.md); 0: the full amplitude from the start">
      <Real unit="s" start="0" min="0"/>
    </ScalarVariable>
    <!-- Driver's position on the hull (ride outputs; docs/vehicle-model.md "Driver and mount kinematics") -->
    <ScalarVariable name="driver.L" valueReference="380" causality="parameter" variability="fixed"
      description="L_d: horizontal offset of the driver's seat from the hull c.g., rearward positive like station[i].L (default -1.5 m: over the front road wheel, between stations 1 and 2; the thesis gives no driver position, docs/vehicle-model.md)">
      <Real unit="m" start="-1.5"/>
    </ScalarVariable>
    <ScalarVariable name="driver.H" valueReference="381" causality="parameter" variability="fixed"
      description="H_d: vertical offset of the driver's seat from the hull c.g., up positive like hull.H_cg (default 0.3 m, a seat above the c.g.; docs/vehicle-model.md)">
      <Real unit="m" start="0.3"/>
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
      description="Length over which a wheel's contact averages the random profile (the track's bridging of short wavelengths: amplitude x sinc(n l_contact)); 0: point contact">
      <Real unit="m" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="terrain.x_start" valueReference="394" causality="parameter" variability="fixed"
      description="Profile distance under road wheel 1 at the start time (random and table terrain): wheel i is at x_start + x - (station[i].L - station[1].L), x the distance travelled">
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
      description="Forward speed, integrated to the distance travelled x (e.g. from a driveline model; Ch. 6.4: 4.17 or 6.94 m/s); range [-30, 30] m/s (108 km/h)">
      <Real unit="m/s" displayUnit="km/h" start="4.17" min="-30" max="30"/>
    </ScalarVariable>
    <ScalarVariable name="y_R[1]" valueReference="402" causality="input" variability="continuous"
      description="Terrain elevation under road wheel 1, used when terrain.kind = input; range [-1, 1] m, three times the thesis bump (0.3048 m)">
      <Real unit="m" displayUnit="mm" start="0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="y_R[2]" valueReference="403" causality="input" variability="continuous"
      description="Terrain elevation under road wheel 2, used when terrain.kind = input; range [-1, 1] m, three times the thesis bump (0.3048 m)">
      <Real unit="m" displayUnit="mm" start="0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="y_R[3]" valueReference="404" causality="input" variability="continuous"
      description="Terrain elevation under road wheel 3, used when terrain.kind = input; range [-1, 1] m, three times the thesis bump (0.3048 m)">
      <Real unit="m" displayUnit="mm" start="0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="y_R[4]" valueReference="405" causality="input" variability="continuous"
      description="Terrain elevation under road wheel 4, used when terrain.kind = input; range [-1, 1] m, three times the thesis bump (0.3048 m)">
      <Real unit="m" displayUnit="mm" start="0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="y_R[5]" valueReference="406" causality="input" variability="continuous"
      description="Terrain elevation under road wheel 5, used when terrain.kind = input; range [-1, 1] m, three times the thesis bump (0.3048 m)">
      <Real unit="m" displayUnit="mm" start="0" min="-1" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="station[1].u_orifice" valueReference="410" causality="input" variability="continuous"
      description="Orifice-area factor of station 1 if hydropneumatic: effective orifice area u_orifice strut.A_o (a semi-active controller's command); must stay &gt; 0; at most 10">
      <Real start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="station[2].u_orifice" valueReference="411" causality="input" variability="continuous"
      description="Orifice-area factor of station 2 if hydropneumatic: effective orifice area u_orifice strut.A_o (a semi-active controller's command); must stay &gt; 0; at most 10">
      <Real start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="station[3].u_orifice" valueReference="412" causality="input" variability="continuous"
      description="Orifice-area factor of station 3 if hydropneumatic: effective orifice area u_orifice strut.A_o (a semi-active controller's command); must stay &gt; 0; at most 10">
      <Real start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="station[4].u_orifice" valueReference="413" causality="input" variability="continuous"
      description="Orifice-area factor of station 4 if hydropneumatic: effective orifice area u_orifice strut.A_o (a semi-active controller's command); must stay &gt; 0; at most 10">
      <Real start="1" min="0" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="station[5].u_orifice" valueReference="414" causality="input" variability="continuous"
      description="Orifice-area factor of station 5 if hydropneumatic: effective orifice area u_orifice strut.A_o (a semi-active controller's command); must stay &gt; 0; at most 10">
      <Real start="1" min="0" max="10"/>
    </ScalarVariable>
    <!-- Hull outputs -->
    <ScalarVariable name="y_h" valueReference="501" causality="output" variability="continuous" initial="calculated"
      description="Hull c.g. bounce from static equilibrium, up positive">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="v_h" valueReference="502" causality="output" variability="continuous" initial="calculated"
      description="Hull c.g. bounce velocity">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="a_h" valueReference="503" causality="output" variability="continuous" initial="calculated"
      description="Hull c.g. bounce acceleration">
      <Real unit="m/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" initialization="y_R[1] y_R[2] y_R[3] y_R[4] y_R[5]" parameters="arm.theta_o arm.zeta hull.H_cg hull.J_h hull.L_cg hull.M_h station[*].L strut.M_fp strut.fluid terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start track.K_p track.K_w wheel[*].m_w"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="phi_h" valueReference="504" causality="output" variability="continuous" initial="calculated"
      description="Hull pitch from static equilibrium, positive raising the front (sprocket end)">
      <Real unit="rad" displayUnit="deg"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="omega_h" valueReference="505" causality="output" variability="continuous" initial="calculated"
      description="Hull pitch rate">
      <Real unit="rad/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="alpha_h" valueReference="506" causality="output" variability="continuous" initial="calculated"
      description="Hull pitch acceleration">
      <Real unit="rad/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" initialization="y_R[1] y_R[2] y_R[3] y_R[4] y_R[5]" parameters="arm.theta_o arm.zeta hull.H_cg hull.J_h hull.L_cg hull.M_h station[*].L strut.M_fp strut.fluid terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start track.K_p track.K_w wheel[*].m_w"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="507" causality="output" variability="continuous" initial="calculated"
      description="Distance travelled since the start time, the integral of v_x">
      <Real unit="m"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <!-- Wheel outputs -->
    <ScalarVariable name="wheel[1].y" valueReference="510" causality="output" variability="continuous" initial="calculated"
      description="Road wheel 1 bounce from static equilibrium, up positive">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[2].y" valueReference="511" causality="output" variability="continuous" initial="calculated"
      description="Road wheel 2 bounce from static equilibrium, up positive">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[3].y" valueReference="512" causality="output" variability="continuous" initial="calculated"
      description="Road wheel 3 bounce from static equilibrium, up positive">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[4].y" valueReference="513" causality="output" variability="continuous" initial="calculated"
      description="Road wheel 4 bounce from static equilibrium, up positive">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[5].y" valueReference="514" causality="output" variability="continuous" initial="calculated"
      description="Road wheel 5 bounce from static equilibrium, up positive">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[1].v" valueReference="515" causality="output" variability="continuous" initial="calculated"
      description="Road wheel 1 bounce velocity">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[2].v" valueReference="516" causality="output" variability="continuous" initial="calculated"
      description="Road wheel 2 bounce velocity">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[3].v" valueReference="517" causality="output" variability="continuous" initial="calculated"
      description="Road wheel 3 bounce velocity">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[4].v" valueReference="518" causality="output" variability="continuous" initial="calculated"
      description="Road wheel 4 bounce velocity">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[5].v" valueReference="519" causality="output" variability="continuous" initial="calculated"
      description="Road wheel 5 bounce velocity">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[1].y_R" valueReference="520" causality="output" variability="continuous" initial="calculated"
      description="Terrain elevation applied under road wheel 1">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" initialization="y_R[1]" parameters="terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[2].y_R" valueReference="521" causality="output" variability="continuous" initial="calculated"
      description="Terrain elevation applied under road wheel 2">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" initialization="y_R[2]" parameters="station[1].L station[2].L terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[3].y_R" valueReference="522" causality="output" variability="continuous" initial="calculated"
      description="Terrain elevation applied under road wheel 3">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" initialization="y_R[3]" parameters="station[1].L station[3].L terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[4].y_R" valueReference="523" causality="output" variability="continuous" initial="calculated"
      description="Terrain elevation applied under road wheel 4">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" initialization="y_R[4]" parameters="station[1].L station[4].L terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="wheel[5].y_R" valueReference="524" causality="output" variability="continuous" initial="calculated"
      description="Terrain elevation applied under road wheel 5">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" initialization="y_R[5]" parameters="station[1].L station[5].L terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start"/></Tool></Annotations>
    </ScalarVariable>
    <!-- Station outputs -->
    <ScalarVariable name="station[1].theta" valueReference="530" causality="output" variability="continuous" initial="calculated"
      description="theta_1: trailing-arm rotation from static (eq. A.14), positive lowering the wheel relative to the hull">
      <Real unit="rad" displayUnit="deg"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].theta" valueReference="531" causality="output" variability="continuous" initial="calculated"
      description="theta_2: trailing-arm rotation from static (eq. A.14), positive lowering the wheel relative to the hull">
      <Real unit="rad" displayUnit="deg"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].theta" valueReference="532" causality="output" variability="continuous" initial="calculated"
      description="theta_3: trailing-arm rotation from static (eq. A.14), positive lowering the wheel relative to the hull">
      <Real unit="rad" displayUnit="deg"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].theta" valueReference="533" causality="output" variability="continuous" initial="calculated"
      description="theta_4: trailing-arm rotation from static (eq. A.14), positive lowering the wheel relative to the hull">
      <Real unit="rad" displayUnit="deg"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].theta" valueReference="534" causality="output" variability="continuous" initial="calculated"
      description="theta_5: trailing-arm rotation from static (eq. A.14), positive lowering the wheel relative to the hull">
      <Real unit="rad" displayUnit="deg"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[1].s" valueReference="535" causality="output" variability="continuous" initial="calculated"
      description="Compression of station 1 along its shock axis from static (eqs. 4.6, 4.7), positive when the mounts close">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].s" valueReference="536" causality="output" variability="continuous" initial="calculated"
      description="Compression of station 2 along its shock axis from static (eqs. 4.6, 4.7), positive when the mounts close">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].s" valueReference="537" causality="output" variability="continuous" initial="calculated"
      description="Compression of station 3 along its shock axis from static (eqs. 4.6, 4.7), positive when the mounts close">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].s" valueReference="538" causality="output" variability="continuous" initial="calculated"
      description="Compression of station 4 along its shock axis from static (eqs. 4.6, 4.7), positive when the mounts close">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].s" valueReference="539" causality="output" variability="continuous" initial="calculated"
      description="Compression of station 5 along its shock axis from static (eqs. 4.6, 4.7), positive when the mounts close">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[1].F" valueReference="540" causality="output" variability="continuous" initial="calculated"
      description="Force of station 1 along its shock axis, positive pushing the mounts apart: the damper force, or the strut's total force (static + dynamic); 0 for a bare torsion bar">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[1].kind strut.M_fp strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].F" valueReference="541" causality="output" variability="continuous" initial="calculated"
      description="Force of station 2 along its shock axis, positive pushing the mounts apart: the damper force, or the strut's total force (static + dynamic); 0 for a bare torsion bar">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[2].kind strut.M_fp strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].F" valueReference="542" causality="output" variability="continuous" initial="calculated"
      description="Force of station 3 along its shock axis, positive pushing the mounts apart: the damper force, or the strut's total force (static + dynamic); 0 for a bare torsion bar">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[3].kind strut.M_fp strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].F" valueReference="543" causality="output" variability="continuous" initial="calculated"
      description="Force of station 4 along its shock axis, positive pushing the mounts apart: the damper force, or the strut's total force (static + dynamic); 0 for a bare torsion bar">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[4].kind strut.M_fp strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].F" valueReference="544" causality="output" variability="continuous" initial="calculated"
      description="Force of station 5 along its shock axis, positive pushing the mounts apart: the damper force, or the strut's total force (static + dynamic); 0 for a bare torsion bar">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[5].kind strut.M_fp strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[1].p_gas" valueReference="545" causality="output" variability="continuous" initial="calculated"
      description="Absolute gas pressure of the strut at station 1 (eqs. 2.30-2.33); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[1].kind strut.A_p strut.P_at strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].p_gas" valueReference="546" causality="output" variability="continuous" initial="calculated"
      description="Absolute gas pressure of the strut at station 2 (eqs. 2.30-2.33); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[2].kind strut.A_p strut.P_at strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].p_gas" valueReference="547" causality="output" variability="continuous" initial="calculated"
      description="Absolute gas pressure of the strut at station 3 (eqs. 2.30-2.33); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[3].kind strut.A_p strut.P_at strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].p_gas" valueReference="548" causality="output" variability="continuous" initial="calculated"
      description="Absolute gas pressure of the strut at station 4 (eqs. 2.30-2.33); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[4].kind strut.A_p strut.P_at strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].p_gas" valueReference="549" causality="output" variability="continuous" initial="calculated"
      description="Absolute gas pressure of the strut at station 5 (eqs. 2.30-2.33); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[5].kind strut.A_p strut.P_at strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[1].p_1" valueReference="550" causality="output" variability="continuous" initial="calculated"
      description="Absolute fluid pressure in chamber I of the strut at station 1 (eqs. 2.23, 2.44); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[1].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].p_1" valueReference="551" causality="output" variability="continuous" initial="calculated"
      description="Absolute fluid pressure in chamber I of the strut at station 2 (eqs. 2.23, 2.44); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[2].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].p_1" valueReference="552" causality="output" variability="continuous" initial="calculated"
      description="Absolute fluid pressure in chamber I of the strut at station 3 (eqs. 2.23, 2.44); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[3].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].p_1" valueReference="553" causality="output" variability="continuous" initial="calculated"
      description="Absolute fluid pressure in chamber I of the strut at station 4 (eqs. 2.23, 2.44); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[4].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].p_1" valueReference="554" causality="output" variability="continuous" initial="calculated"
      description="Absolute fluid pressure in chamber I of the strut at station 5 (eqs. 2.23, 2.44); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[5].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[1].p_2" valueReference="555" causality="output" variability="continuous" initial="calculated"
      description="Absolute fluid pressure in chamber II of the strut at station 1 (eqs. 2.26, 2.47); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[1].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].p_2" valueReference="556" causality="output" variability="continuous" initial="calculated"
      description="Absolute fluid pressure in chamber II of the strut at station 2 (eqs. 2.26, 2.47); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[2].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].p_2" valueReference="557" causality="output" variability="continuous" initial="calculated"
      description="Absolute fluid pressure in chamber II of the strut at station 3 (eqs. 2.26, 2.47); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[3].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].p_2" valueReference="558" causality="output" variability="continuous" initial="calculated"
      description="Absolute fluid pressure in chamber II of the strut at station 4 (eqs. 2.26, 2.47); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[4].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].p_2" valueReference="559" causality="output" variability="continuous" initial="calculated"
      description="Absolute fluid pressure in chamber II of the strut at station 5 (eqs. 2.26, 2.47); 0 where the station is not hydropneumatic">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[5].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[1].Q_orifice" valueReference="560" causality="output" variability="continuous" initial="calculated"
      description="Orifice volume flow of the strut at station 1, positive from chamber I to II (eqs. 2.20, 2.42); 0 where the station is not hydropneumatic">
      <Real unit="m3/s" displayUnit="l/min"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].Q_orifice" valueReference="561" causality="output" variability="continuous" initial="calculated"
      description="Orifice volume flow of the strut at station 2, positive from chamber I to II (eqs. 2.20, 2.42); 0 where the station is not hydropneumatic">
      <Real unit="m3/s" displayUnit="l/min"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].Q_orifice" valueReference="562" causality="output" variability="continuous" initial="calculated"
      description="Orifice volume flow of the strut at station 3, positive from chamber I to II (eqs. 2.20, 2.42); 0 where the station is not hydropneumatic">
      <Real unit="m3/s" displayUnit="l/min"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].Q_orifice" valueReference="563" causality="output" variability="continuous" initial="calculated"
      description="Orifice volume flow of the strut at station 4, positive from chamber I to II (eqs. 2.20, 2.42); 0 where the station is not hydropneumatic">
      <Real unit="m3/s" displayUnit="l/min"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].Q_orifice" valueReference="564" causality="output" variability="continuous" initial="calculated"
      description="Orifice volume flow of the strut at station 5, positive from chamber I to II (eqs. 2.20, 2.42); 0 where the station is not hydropneumatic">
      <Real unit="m3/s" displayUnit="l/min"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[1].cavitation" valueReference="565" causality="output" variability="discrete" initial="calculated"
      description="True while a hydraulic chamber of the strut at station 1 is below zero absolute pressure: outside the thesis model's physical validity (note N21)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[1].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].cavitation" valueReference="566" causality="output" variability="discrete" initial="calculated"
      description="True while a hydraulic chamber of the strut at station 2 is below zero absolute pressure: outside the thesis model's physical validity (note N21)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[2].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].cavitation" valueReference="567" causality="output" variability="discrete" initial="calculated"
      description="True while a hydraulic chamber of the strut at station 3 is below zero absolute pressure: outside the thesis model's physical validity (note N21)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[3].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].cavitation" valueReference="568" causality="output" variability="discrete" initial="calculated"
      description="True while a hydraulic chamber of the strut at station 4 is below zero absolute pressure: outside the thesis model's physical validity (note N21)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[4].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].cavitation" valueReference="569" causality="output" variability="discrete" initial="calculated"
      description="True while a hydraulic chamber of the strut at station 5 is below zero absolute pressure: outside the thesis model's physical validity (note N21)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[5].kind strut.A_p strut.M_fp strut.P_at strut.fluid strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[1].large_angle" valueReference="570" causality="output" variability="discrete" initial="calculated"
      description="True while the arm rotation at station 1 is beyond the small-angle range, |station[1].theta| &gt; 0.6 rad, far outside the thesis model's validity (note N20; the model runs as stated)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].large_angle" valueReference="571" causality="output" variability="discrete" initial="calculated"
      description="True while the arm rotation at station 2 is beyond the small-angle range, |station[2].theta| &gt; 0.6 rad, far outside the thesis model's validity (note N20; the model runs as stated)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].large_angle" valueReference="572" causality="output" variability="discrete" initial="calculated"
      description="True while the arm rotation at station 3 is beyond the small-angle range, |station[3].theta| &gt; 0.6 rad, far outside the thesis model's validity (note N20; the model runs as stated)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].large_angle" valueReference="573" causality="output" variability="discrete" initial="calculated"
      description="True while the arm rotation at station 4 is beyond the small-angle range, |station[4].theta| &gt; 0.6 rad, far outside the thesis model's validity (note N20; the model runs as stated)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].large_angle" valueReference="574" causality="output" variability="discrete" initial="calculated"
      description="True while the arm rotation at station 5 is beyond the small-angle range, |station[5].theta| &gt; 0.6 rad, far outside the thesis model's validity (note N20; the model runs as stated)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <!-- Design conditions of the strut at each hydropneumatic station (constant over the run; the warnings at initialization) -->
    <ScalarVariable name="station[1].stop_beyond_gas" valueReference="610" causality="output" variability="discrete" initial="calculated"
      description="True when station 1 is hydropneumatic and its strut's compression stop lies beyond the static gas column, strut.A_p strut.d_1 &gt;= V3phi (eqs. 2.7, 2.18, with the station's static force of note N17): the gas, not the stop, limits compression; false at a torsion-bar station; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[1].kind strut.A_p strut.P_at strut.P_g1 strut.V_g1 strut.d_1 strut.gamma strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].stop_beyond_gas" valueReference="611" causality="output" variability="discrete" initial="calculated"
      description="True when station 2 is hydropneumatic and its strut's compression stop lies beyond the static gas column, strut.A_p strut.d_1 &gt;= V3phi (eqs. 2.7, 2.18, with the station's static force of note N17): the gas, not the stop, limits compression; false at a torsion-bar station; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[2].kind strut.A_p strut.P_at strut.P_g1 strut.V_g1 strut.d_1 strut.gamma strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].stop_beyond_gas" valueReference="612" causality="output" variability="discrete" initial="calculated"
      description="True when station 3 is hydropneumatic and its strut's compression stop lies beyond the static gas column, strut.A_p strut.d_1 &gt;= V3phi (eqs. 2.7, 2.18, with the station's static force of note N17): the gas, not the stop, limits compression; false at a torsion-bar station; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[3].kind strut.A_p strut.P_at strut.P_g1 strut.V_g1 strut.d_1 strut.gamma strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].stop_beyond_gas" valueReference="613" causality="output" variability="discrete" initial="calculated"
      description="True when station 4 is hydropneumatic and its strut's compression stop lies beyond the static gas column, strut.A_p strut.d_1 &gt;= V3phi (eqs. 2.7, 2.18, with the station's static force of note N17): the gas, not the stop, limits compression; false at a torsion-bar station; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[4].kind strut.A_p strut.P_at strut.P_g1 strut.V_g1 strut.d_1 strut.gamma strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].stop_beyond_gas" valueReference="614" causality="output" variability="discrete" initial="calculated"
      description="True when station 5 is hydropneumatic and its strut's compression stop lies beyond the static gas column, strut.A_p strut.d_1 &gt;= V3phi (eqs. 2.7, 2.18, with the station's static force of note N17): the gas, not the stop, limits compression; false at a torsion-bar station; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[5].kind strut.A_p strut.P_at strut.P_g1 strut.V_g1 strut.d_1 strut.gamma strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[1].precharge_above_static" valueReference="615" causality="output" variability="discrete" initial="calculated"
      description="True when station 1 is hydropneumatic and its strut's precharge is above the static gas pressure, strut.P_g1 &gt; P3phi = F_static/strut.A_p + strut.P_at (eq. 2.5, static force of note N17): a real strut would rest on its rebound stop, the model follows eq. 2.7; false at a torsion-bar station; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[1].kind strut.A_p strut.P_at strut.P_g1 strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].precharge_above_static" valueReference="616" causality="output" variability="discrete" initial="calculated"
      description="True when station 2 is hydropneumatic and its strut's precharge is above the static gas pressure, strut.P_g1 &gt; P3phi = F_static/strut.A_p + strut.P_at (eq. 2.5, static force of note N17): a real strut would rest on its rebound stop, the model follows eq. 2.7; false at a torsion-bar station; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[2].kind strut.A_p strut.P_at strut.P_g1 strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].precharge_above_static" valueReference="617" causality="output" variability="discrete" initial="calculated"
      description="True when station 3 is hydropneumatic and its strut's precharge is above the static gas pressure, strut.P_g1 &gt; P3phi = F_static/strut.A_p + strut.P_at (eq. 2.5, static force of note N17): a real strut would rest on its rebound stop, the model follows eq. 2.7; false at a torsion-bar station; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[3].kind strut.A_p strut.P_at strut.P_g1 strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].precharge_above_static" valueReference="618" causality="output" variability="discrete" initial="calculated"
      description="True when station 4 is hydropneumatic and its strut's precharge is above the static gas pressure, strut.P_g1 &gt; P3phi = F_static/strut.A_p + strut.P_at (eq. 2.5, static force of note N17): a real strut would rest on its rebound stop, the model follows eq. 2.7; false at a torsion-bar station; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[4].kind strut.A_p strut.P_at strut.P_g1 strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].precharge_above_static" valueReference="619" causality="output" variability="discrete" initial="calculated"
      description="True when station 5 is hydropneumatic and its strut's precharge is above the static gas pressure, strut.P_g1 &gt; P3phi = F_static/strut.A_p + strut.P_at (eq. 2.5, static force of note N17): a real strut would rest on its rebound stop, the model follows eq. 2.7; false at a torsion-bar station; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h station[5].kind strut.A_p strut.P_at strut.P_g1 strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[1].chamber_1_can_empty" valueReference="620" causality="output" variability="discrete" initial="calculated"
      description="True when station 1 is hydropneumatic with the compressible fluid and its compression stop lies beyond the static volume of chamber I, strut.A_p strut.d_1 &gt;= strut.V_1 (eq. 2.18, eqs. 2.43-2.46, note N4): the chamber can empty before the stop engages; false otherwise; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="station[1].kind strut.A_p strut.V_1 strut.d_1 strut.fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].chamber_1_can_empty" valueReference="621" causality="output" variability="discrete" initial="calculated"
      description="True when station 2 is hydropneumatic with the compressible fluid and its compression stop lies beyond the static volume of chamber I, strut.A_p strut.d_1 &gt;= strut.V_1 (eq. 2.18, eqs. 2.43-2.46, note N4): the chamber can empty before the stop engages; false otherwise; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="station[2].kind strut.A_p strut.V_1 strut.d_1 strut.fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].chamber_1_can_empty" valueReference="622" causality="output" variability="discrete" initial="calculated"
      description="True when station 3 is hydropneumatic with the compressible fluid and its compression stop lies beyond the static volume of chamber I, strut.A_p strut.d_1 &gt;= strut.V_1 (eq. 2.18, eqs. 2.43-2.46, note N4): the chamber can empty before the stop engages; false otherwise; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="station[3].kind strut.A_p strut.V_1 strut.d_1 strut.fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].chamber_1_can_empty" valueReference="623" causality="output" variability="discrete" initial="calculated"
      description="True when station 4 is hydropneumatic with the compressible fluid and its compression stop lies beyond the static volume of chamber I, strut.A_p strut.d_1 &gt;= strut.V_1 (eq. 2.18, eqs. 2.43-2.46, note N4): the chamber can empty before the stop engages; false otherwise; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="station[4].kind strut.A_p strut.V_1 strut.d_1 strut.fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].chamber_1_can_empty" valueReference="624" causality="output" variability="discrete" initial="calculated"
      description="True when station 5 is hydropneumatic with the compressible fluid and its compression stop lies beyond the static volume of chamber I, strut.A_p strut.d_1 &gt;= strut.V_1 (eq. 2.18, eqs. 2.43-2.46, note N4): the chamber can empty before the stop engages; false otherwise; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="station[5].kind strut.A_p strut.V_1 strut.d_1 strut.fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[1].chamber_2_can_empty" valueReference="625" causality="output" variability="discrete" initial="calculated"
      description="True when station 1 is hydropneumatic with the compressible fluid and its rebound stop lies beyond the static volume of chamber II, strut.A_p strut.d_2 &gt;= strut.V_2 (eq. 2.18, eqs. 2.47-2.49, note N4): the chamber can empty before the stop engages; false otherwise; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="station[1].kind strut.A_p strut.V_2 strut.d_2 strut.fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].chamber_2_can_empty" valueReference="626" causality="output" variability="discrete" initial="calculated"
      description="True when station 2 is hydropneumatic with the compressible fluid and its rebound stop lies beyond the static volume of chamber II, strut.A_p strut.d_2 &gt;= strut.V_2 (eq. 2.18, eqs. 2.47-2.49, note N4): the chamber can empty before the stop engages; false otherwise; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="station[2].kind strut.A_p strut.V_2 strut.d_2 strut.fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].chamber_2_can_empty" valueReference="627" causality="output" variability="discrete" initial="calculated"
      description="True when station 3 is hydropneumatic with the compressible fluid and its rebound stop lies beyond the static volume of chamber II, strut.A_p strut.d_2 &gt;= strut.V_2 (eq. 2.18, eqs. 2.47-2.49, note N4): the chamber can empty before the stop engages; false otherwise; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="station[3].kind strut.A_p strut.V_2 strut.d_2 strut.fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].chamber_2_can_empty" valueReference="628" causality="output" variability="discrete" initial="calculated"
      description="True when station 4 is hydropneumatic with the compressible fluid and its rebound stop lies beyond the static volume of chamber II, strut.A_p strut.d_2 &gt;= strut.V_2 (eq. 2.18, eqs. 2.47-2.49, note N4): the chamber can empty before the stop engages; false otherwise; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="station[4].kind strut.A_p strut.V_2 strut.d_2 strut.fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].chamber_2_can_empty" valueReference="629" causality="output" variability="discrete" initial="calculated"
      description="True when station 5 is hydropneumatic with the compressible fluid and its rebound stop lies beyond the static volume of chamber II, strut.A_p strut.d_2 &gt;= strut.V_2 (eq. 2.18, eqs. 2.47-2.49, note N4): the chamber can empty before the stop engages; false otherwise; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="station[5].kind strut.A_p strut.V_2 strut.d_2 strut.fluid"/></Tool></Annotations>
    </ScalarVariable>
    <!-- Rates for controllers and the driver (docs/vehicle-model.md "Driver and mount kinematics") -->
    <ScalarVariable name="station[1].v" valueReference="575" causality="output" variability="continuous" initial="calculated"
      description="Compression rate of station 1 along its shock axis, d/dt station[1].s (eqs. 4.6, 4.7, A.26), positive when the mounts close">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].v" valueReference="576" causality="output" variability="continuous" initial="calculated"
      description="Compression rate of station 2 along its shock axis, d/dt station[2].s (eqs. 4.6, 4.7, A.26), positive when the mounts close">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].v" valueReference="577" causality="output" variability="continuous" initial="calculated"
      description="Compression rate of station 3 along its shock axis, d/dt station[3].s (eqs. 4.6, 4.7, A.26), positive when the mounts close">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].v" valueReference="578" causality="output" variability="continuous" initial="calculated"
      description="Compression rate of station 4 along its shock axis, d/dt station[4].s (eqs. 4.6, 4.7, A.26), positive when the mounts close">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].v" valueReference="579" causality="output" variability="continuous" initial="calculated"
      description="Compression rate of station 5 along its shock axis, d/dt station[5].s (eqs. 4.6, 4.7, A.26), positive when the mounts close">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[1].v_mount" valueReference="580" causality="output" variability="continuous" initial="calculated"
      description="Absolute vertical velocity of the hull at the shock-absorber hull mount B_1 of station 1, up positive: v_h - (station[1].L_s - hull.L_cg) omega_h (A.18)">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[2].v_mount" valueReference="581" causality="output" variability="continuous" initial="calculated"
      description="Absolute vertical velocity of the hull at the shock-absorber hull mount B_2 of station 2, up positive: v_h - (station[2].L_s - hull.L_cg) omega_h (A.18)">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[3].v_mount" valueReference="582" causality="output" variability="continuous" initial="calculated"
      description="Absolute vertical velocity of the hull at the shock-absorber hull mount B_3 of station 3, up positive: v_h - (station[3].L_s - hull.L_cg) omega_h (A.18)">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[4].v_mount" valueReference="583" causality="output" variability="continuous" initial="calculated"
      description="Absolute vertical velocity of the hull at the shock-absorber hull mount B_4 of station 4, up positive: v_h - (station[4].L_s - hull.L_cg) omega_h (A.18)">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="station[5].v_mount" valueReference="584" causality="output" variability="continuous" initial="calculated"
      description="Absolute vertical velocity of the hull at the shock-absorber hull mount B_5 of station 5, up positive: v_h - (station[5].L_s - hull.L_cg) omega_h (A.18)">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="driver.v_z" valueReference="590" causality="output" variability="continuous" initial="calculated"
      description="Vertical velocity of the driver's seat (driver.L, driver.H), up positive: v_h - driver.L omega_h (A.18)">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="driver.a_z" valueReference="591" causality="output" variability="continuous" initial="calculated"
      description="Vertical acceleration of the driver's seat, up positive: a_h - driver.L alpha_h (A.18)">
      <Real unit="m/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" initialization="y_R[1] y_R[2] y_R[3] y_R[4] y_R[5]" parameters="arm.theta_o arm.zeta driver.L hull.H_cg hull.J_h hull.L_cg hull.M_h station[*].L strut.M_fp strut.fluid terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start track.K_p track.K_w wheel[*].m_w"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="driver.a_x" valueReference="592" causality="output" variability="continuous" initial="calculated"
      description="Longitudinal acceleration of the driver's seat, forward positive: the derivative of v_x over the last step (its input derivative; 0 when the host gives none) minus driver.H alpha_h (A.18)">
      <Real unit="m/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" initialization="y_R[1] y_R[2] y_R[3] y_R[4] y_R[5]" parameters="arm.theta_o arm.zeta driver.H hull.H_cg hull.J_h hull.L_cg hull.M_h station[*].L strut.M_fp strut.fluid terrain.Gd_n0 terrain.file terrain.interpolation terrain.iso_class terrain.kind terrain.l_contact terrain.n_harmonics terrain.n_max terrain.n_min terrain.r_B terrain.seed terrain.w terrain.x_o terrain.x_start track.K_p track.K_w wheel[*].m_w"/></Tool></Annotations>
    </ScalarVariable>
    <!-- Ride metrics at the driver (ISO 2631-1; docs/terrain-and-ride.md) -->
    <ScalarVariable name="ride.a_wz" valueReference="700" causality="output" variability="continuous" initial="calculated"
      description="ISO 2631-1 Wk-weighted vertical acceleration of the driver's seat, driver.a_z through the standard's Wk filter (band limiting included), sampled every 0.5 ms from the integrator's continuous extension (docs/terrain-and-ride.md)">
      <Real unit="m/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="ride.a_wz_rms" valueReference="701" causality="output" variability="continuous" initial="calculated"
      description="Running r.m.s. of ride.a_wz over 1 s, exponential window (ISO 2631-1 eq. 3, tau = 1 s)">
      <Real unit="m/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="ride.a_wz_overall" valueReference="702" causality="output" variability="continuous" initial="calculated"
      description="Overall r.m.s. of ride.a_wz since the start time (ISO 2631-1 eq. 1)">
      <Real unit="m/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="ride.mtvv_z" valueReference="703" causality="output" variability="continuous" initial="calculated"
      description="Maximum transient vibration value of ride.a_wz since the start: the largest ride.a_wz_rms (ISO 2631-1 eq. 4)">
      <Real unit="m/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="ride.vdv_z" valueReference="704" causality="output" variability="continuous" initial="calculated"
      description="Vibration dose value of ride.a_wz since the start, (integral of ride.a_wz^4 dt)^(1/4), in m/s^1.75 (no FMI unit: FMI 2.0 base-unit exponents are integers) (ISO 2631-1 eq. 5)">
      <Real/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="ride.alpha_we_overall" valueReference="705" causality="output" variability="continuous" initial="calculated"
      description="Overall r.m.s. since the start of the ISO 2631-1 We-weighted hull pitch acceleration alpha_h (rotational weighting, band limiting included)">
      <Real unit="rad/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <!-- Calculated parameters -->
    <ScalarVariable name="strut.F_static" valueReference="601" causality="calculatedParameter" variability="fixed" initial="calculated"
      description="Static force of each hydropneumatic strut from strut.sizing (note N17): W/G or W (R/r_s) cos(theta_o), W = M_h g/5">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="arm.R arm.lambda arm.r_s arm.theta_o arm.zeta hull.M_h strut.sizing"/></Tool></Annotations>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
