<?xml version="1.0" encoding="UTF-8"?>
<!--
  Hand-written FMI 2.0 model description of the base-excited hydropneumatic isolator: the single
  source of truth of this FMU's interface. build.rs validates it, adds the guid, generationTool and
  the derived ModelStructure, and generates the Rust tables from it. Do not write guid or
  ModelStructure here.
  Value references: 1-22 strut parameters, 30-32 solver parameters, 101-114 strut outputs (the same
  in every FMU carrying a strut), 301+ model parameters, 401+ inputs, 501+ model outputs.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="HydropneumaticIsolator"
  description="Base-excited single-DOF isolator (F. R. Joo, Fig. 2.5b): a mass M on one hydropneumatic strut, with the Ch. 3.5 linear-spring comparator and the Ch. 3.3 base excitations (rounded step, rounded pulse, harmonic) or a base motion from the inputs"
  author="hydropneumatic contributors"
  version="0.1.0"
  license="MIT"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="HydropneumaticIsolator"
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
    <Unit name="Pa"><BaseUnit kg="1" m="-1" s="-2"/><DisplayUnit name="bar" factor="1e-5"/><DisplayUnit name="MPa" factor="1e-6"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/><DisplayUnit name="cm2" factor="10000"/><DisplayUnit name="mm2" factor="1000000"/></Unit>
    <Unit name="m3"><BaseUnit m="3"/><DisplayUnit name="l" factor="1000"/></Unit>
    <Unit name="m3/s"><BaseUnit m="3" s="-1"/><DisplayUnit name="l/min" factor="60000"/></Unit>
    <Unit name="N/m"><BaseUnit kg="1" s="-2"/><DisplayUnit name="kN/m" factor="0.001"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="s"><BaseUnit s="1"/><DisplayUnit name="ms" factor="1000"/></Unit>
    <Unit name="rad/s"><BaseUnit s="-1" rad="1"/></Unit>
    <Unit name="Hz"><BaseUnit s="-1"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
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
    <SimpleType name="Spring" description="Suspension spring of the isolator">
      <Enumeration>
        <Item name="hydropneumatic" value="1" description="The hydropneumatic strut (Ch. 2)"/>
        <Item name="linear" value="2" description="Linear-spring comparator, K_lin from the static gas state, same orifice, friction and stops (eqs. 3.24-3.26, note N8)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="ExcitationKind" description="Base excitation of the isolator">
      <Enumeration>
        <Item name="input" value="1" description="Base motion from the inputs z_o, v_o, a_o"/>
        <Item name="rounded_step" value="2" description="Rounded step displacement (eq. 3.5)"/>
        <Item name="rounded_pulse" value="3" description="Rounded pulse displacement (eq. 3.6, velocity per note N9)"/>
        <Item name="harmonic" value="4" description="z_o = Z sin(2 pi f (t - t_0)) from rest"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Errors: invalid parameters or inputs, illegal call sequences, failed steps"/>
    <Category name="logStatusWarning" description="Warnings: suspicious but legal designs, results outside the model's physical validity (cavitation)"/>
    <Category name="logEvents" description="Noteworthy moments of a run: a bump stop engaged, a warning condition cleared"/>
    <Category name="logAll" description="Every message, including verbose diagnostics of each call"/>
  </LogCategories>

  <!-- 10 s of the 0.05 m, 1 Hz harmonic: the thesis's resonance case -->
  <DefaultExperiment startTime="0" stopTime="10" tolerance="1e-6" stepSize="0.01"/>

  <ModelVariables>
    <!-- Strut parameters (Table 2.1, note N2-N5) -->
    <ScalarVariable name="strut.A_p" valueReference="1" causality="parameter" variability="fixed"
      description="A_p: cross-sectional area of the main piston (eqs. 2.1, 2.21)">
      <Real unit="m2" displayUnit="cm2" start="0.006" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.alpha" valueReference="2" causality="parameter" variability="fixed"
      description="alpha = A_p/A_fp: ratio of main to floating piston area (eq. 2.25)">
      <Real start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.M_fp" valueReference="3" causality="parameter" variability="fixed"
      description="M_fp: floating piston mass (eqs. 2.26, 2.41)">
      <Real unit="kg" start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.rho" valueReference="4" causality="parameter" variability="fixed"
      description="rho: hydraulic fluid density (eqs. 2.20, 2.42)">
      <Real unit="kg/m3" start="797.68" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.n_orifices" valueReference="5" causality="parameter" variability="fixed"
      description="n: number of orifices in the damper plate (eqs. 2.20, 2.42)">
      <Integer start="4" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="strut.C_d" valueReference="6" causality="parameter" variability="fixed"
      description="C_d: orifice discharge coefficient, in (0, 1] (eqs. 2.20, 2.42)">
      <Real start="0.8" min="0" max="1"/>
    </ScalarVariable>
    <ScalarVariable name="strut.A_o" valueReference="7" causality="parameter" variability="fixed"
      description="A_o: area of one orifice (eqs. 2.20, 2.42)">
      <Real unit="m2" displayUnit="mm2" start="3.17e-5" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.F_f" valueReference="8" causality="parameter" variability="fixed"
      description="F_f: Coulomb seal friction of the main piston (eqs. 2.16, 2.17)">
      <Real unit="N" start="50" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.F_cf" valueReference="9" causality="parameter" variability="fixed"
      description="F_cf: Coulomb seal friction of the floating piston, same law as F_f (eq. 2.26; not in Table 2.1, note N3)">
      <Real unit="N" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.dv_p" valueReference="10" causality="parameter" variability="fixed"
      description="delta v_p: half-width of the viscous band of the friction law (eq. 2.17)">
      <Real unit="m/s" start="0.001" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.P_g1" valueReference="11" causality="parameter" variability="fixed"
      description="P_g1: gas precharge pressure, absolute (eqs. 2.7, 2.30)">
      <Real unit="Pa" displayUnit="bar" start="900000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.V_g1" valueReference="12" causality="parameter" variability="fixed"
      description="V_g1: gas volume at the precharge pressure (eqs. 2.7, 2.30)">
      <Real unit="m3" displayUnit="l" start="0.0015" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.gamma" valueReference="13" causality="parameter" variability="fixed"
      description="gamma: polytropic exponent of the gas, 1 isothermal to 1.4 adiabatic (eqs. 2.7, 2.30)">
      <Real start="1.4" min="1"/>
    </ScalarVariable>
    <ScalarVariable name="strut.P_at" valueReference="14" causality="parameter" variability="fixed"
      description="P_at: atmospheric pressure, absolute (eqs. 2.5, 2.26)">
      <Real unit="Pa" displayUnit="bar" start="101300" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.K_s" valueReference="15" causality="parameter" variability="fixed"
      description="K_s: stiffness of the elastic bump stops (eq. 2.18)">
      <Real unit="N/m" displayUnit="kN/m" start="3e7" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.d_1" valueReference="16" causality="parameter" variability="fixed"
      description="d_1: compression travel from static equilibrium before the compression stop engages (eq. 2.18; 0.1 m, note N2)">
      <Real unit="m" displayUnit="mm" start="0.1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.d_2" valueReference="17" causality="parameter" variability="fixed"
      description="d_2: extension travel from static equilibrium before the extension stop engages (eq. 2.18; 0.1 m, note N2)">
      <Real unit="m" displayUnit="mm" start="0.1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.fluid" valueReference="18" causality="parameter" variability="fixed"
      description="Hydraulic fluid model: incompressible (eqs. 2.25-2.38) or compressible with bulk modulus beta (eqs. 2.40-2.49); codes: incompressible = 1, compressible = 2">
      <Integer start="1" min="1" max="2"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="Fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.beta" valueReference="19" causality="parameter" variability="fixed"
      description="beta: bulk modulus of the hydraulic fluid, compressible model only (eqs. 2.43-2.49)">
      <Real unit="Pa" displayUnit="MPa" start="1.374e9" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.V_1" valueReference="20" causality="parameter" variability="fixed"
      description="V_1phi: static fluid volume of chamber I, compressible model only (eq. 2.45; note N4)">
      <Real unit="m3" displayUnit="l" start="0.0012" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.V_2" valueReference="21" causality="parameter" variability="fixed"
      description="V_2phi: static fluid volume of chamber II, compressible model only (eq. 2.48; note N4)">
      <Real unit="m3" displayUnit="l" start="0.0012" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="strut.dp_laminar" valueReference="22" causality="parameter" variability="fixed"
      description="Delta p_t: pressure difference below which the orifice flow of eq. 2.42 is made linear, continuous at the threshold (compressible model; note N5)">
      <Real unit="Pa" start="10" min="0"/>
    </ScalarVariable>

    <!-- Solver parameters -->
    <ScalarVariable name="solver.method" valueReference="30" causality="parameter" variability="fixed"
      description="Internal integrator: adaptive (error-controlled, tolerance from the experiment) or rk4 (fixed step solver.h_rk4); codes: adaptive = 1, rk4 = 2">
      <Integer start="1" min="1" max="2"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="SolverMethod"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="solver.h_rk4" valueReference="31" causality="parameter" variability="fixed"
      description="Internal step of the fixed-step RK4 integrator (solver.method = rk4); the last step before a communication point is shortened to land on it">
      <Real unit="s" displayUnit="ms" start="1e-4" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.h_max" valueReference="32" causality="parameter" variability="fixed"
      description="Largest internal step of the adaptive integrator (solver.method = adaptive). The default 50 ms leaves the isolator's own step (about 18 ms at rtol 1e-6 on the default harmonic) to the error control; excitation breakpoints and bump-stop and friction kinks are landed on whatever the cap">
      <Real unit="s" displayUnit="ms" start="0.05" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_evaluations" valueReference="33" causality="parameter" variability="fixed"
      description="Work budget of one fmi2DoStep: at most this many evaluations of the model's right-hand side (an RK4 step counts 4, a Dormand-Prince step 6, a Rosenbrock step 6 plus N + 2 for a new Jacobian). A step needing more is refused with fmi2Discard and a message saying why (see docs/fmi-layer.md); the default bounds a call to about 0.1 s of work">
      <Integer start="100000" min="1"/>
    </ScalarVariable>

    <!-- Strut outputs -->
    <ScalarVariable name="strut.p_gas" valueReference="101" causality="output" variability="continuous" initial="calculated"
      description="P_gas: absolute gas pressure in chamber III, polytropic law (eqs. 2.30-2.33)">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="z_o" parameters="M excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0 spring strut.A_p strut.P_at strut.P_g1 strut.V_g1 strut.fluid strut.gamma"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.p_1" valueReference="102" causality="output" variability="continuous" initial="calculated"
      description="P_1: absolute fluid pressure in chamber I, above the main piston (eqs. 2.23, 2.44)">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="z_o v_o a_o" parameters="M excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0 spring strut.A_o strut.A_p strut.C_d strut.F_cf strut.F_f strut.K_s strut.M_fp strut.P_at strut.P_g1 strut.V_g1 strut.alpha strut.d_1 strut.d_2 strut.dv_p strut.fluid strut.gamma strut.n_orifices strut.rho"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.p_2" valueReference="103" causality="output" variability="continuous" initial="calculated"
      description="P_2: absolute fluid pressure in chamber II, beside the floating piston (eqs. 2.26, 2.47)">
      <Real unit="Pa" displayUnit="bar"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="z_o v_o a_o" parameters="M excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0 spring strut.A_o strut.A_p strut.C_d strut.F_cf strut.F_f strut.K_s strut.M_fp strut.P_at strut.P_g1 strut.V_g1 strut.alpha strut.d_1 strut.d_2 strut.dv_p strut.fluid strut.gamma strut.n_orifices strut.rho"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.Q_orifice" valueReference="104" causality="output" variability="continuous" initial="calculated"
      description="Q: volume flow through the damper-plate orifices, positive from chamber I to chamber II (eqs. 2.20, 2.42)">
      <Real unit="m3/s" displayUnit="l/min"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="v_o" parameters="excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0 spring strut.A_p strut.fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.V_gas" valueReference="105" causality="output" variability="continuous" initial="calculated"
      description="V_gas: gas volume in chamber III (eqs. 2.30-2.32)">
      <Real unit="m3" displayUnit="l"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="z_o" parameters="M excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0 spring strut.A_p strut.P_at strut.P_g1 strut.V_g1 strut.fluid strut.gamma"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.z_fp" valueReference="106" causality="output" variability="continuous" initial="calculated"
      description="z_fp: floating piston travel relative to the cylinder from its static position, positive compressing the gas (eqs. 2.25, 2.41)">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="z_o" parameters="excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0 spring strut.alpha strut.fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.F" valueReference="107" causality="output" variability="continuous" initial="calculated"
      description="F: total strut force including the static load, positive pushing the mounts apart: gas spring, orifice damping, seal friction, bump stops and floating-piston inertia (eqs. 2.15, 2.36, 2.40)">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="z_o v_o a_o" parameters="M excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0 spring strut.A_o strut.A_p strut.C_d strut.F_cf strut.F_f strut.K_s strut.M_fp strut.P_at strut.P_g1 strut.V_g1 strut.alpha strut.d_1 strut.d_2 strut.dv_p strut.fluid strut.gamma strut.n_orifices strut.rho"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.F_spring" valueReference="108" causality="output" variability="continuous" initial="calculated"
      description="Gas spring force A_p (P_gas - P_at), including the static load (eqs. 2.30-2.33)">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="z_o" parameters="M excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0 spring strut.A_p strut.P_at strut.P_g1 strut.V_g1 strut.fluid strut.gamma"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.F_damping" valueReference="109" causality="output" variability="continuous" initial="calculated"
      description="Orifice damping force from the pressure drop across the damper plate (eqs. 2.20-2.23, 3.9)">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="v_o" parameters="excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0 spring strut.A_o strut.A_p strut.C_d strut.fluid strut.n_orifices strut.rho"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.F_friction" valueReference="110" causality="output" variability="continuous" initial="calculated"
      description="Seal friction force of the pistons, Coulomb with viscous band (eqs. 2.16, 2.17)">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="v_o" parameters="excitation.kind spring strut.F_cf strut.F_f strut.alpha strut.dv_p"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.F_bumpstop" valueReference="111" causality="output" variability="continuous" initial="calculated"
      description="F_s: elastic bump stop force, zero between the stops (eq. 2.18)">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="z_o" parameters="excitation.kind strut.K_s strut.d_1 strut.d_2"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.s" valueReference="112" causality="output" variability="continuous" initial="calculated"
      description="Strut compression from static equilibrium, positive when the strut shortens">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="z_o" parameters="excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.v" valueReference="113" causality="output" variability="continuous" initial="calculated"
      description="Strut compression rate, positive when the strut shortens">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="v_o" parameters="excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.cavitation" valueReference="114" causality="output" variability="discrete" initial="calculated"
      description="True while the absolute pressure of a hydraulic chamber is below zero: the result is outside the thesis model's physical validity (note N21)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="z_o v_o a_o" parameters="M excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0 spring strut.A_o strut.A_p strut.C_d strut.F_cf strut.F_f strut.K_s strut.M_fp strut.P_at strut.P_g1 strut.V_g1 strut.alpha strut.d_1 strut.d_2 strut.dv_p strut.fluid strut.gamma strut.n_orifices strut.rho"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.stop_beyond_gas" valueReference="115" causality="output" variability="discrete" initial="calculated"
      description="True for a design whose compression stop lies beyond the static gas column, A_p d_1 &gt;= V3phi (eqs. 2.7, 2.18): the gas, not the stop, limits compression; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="M strut.A_p strut.P_at strut.P_g1 strut.V_g1 strut.d_1 strut.gamma"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.precharge_above_static" valueReference="116" causality="output" variability="discrete" initial="calculated"
      description="True for a precharge above the static gas pressure, P_g1 &gt; P3phi (eq. 2.5): a real strut would rest on its rebound stop, the model follows eq. 2.7; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="M strut.A_p strut.P_at strut.P_g1"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.chamber_1_can_empty" valueReference="520" causality="output" variability="discrete" initial="calculated"
      description="True for a compressible-fluid design whose compression stop lies beyond the static volume of hydraulic chamber I, A_p d_1 &gt;= V_1 (eq. 2.18; V_I = V_1 - A_p s, eqs. 2.43-2.46; note N4): the chamber can empty, outside the model's domain, before the stop engages; always false with the incompressible fluid; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="strut.A_p strut.V_1 strut.d_1 strut.fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.chamber_2_can_empty" valueReference="521" causality="output" variability="discrete" initial="calculated"
      description="True for a compressible-fluid design whose rebound stop lies beyond the static volume of hydraulic chamber II, A_p d_2 &gt;= V_2 (eq. 2.18; V_II = V_2 + A_fp z_fp, eqs. 2.47-2.49; note N4): the chamber can empty before the stop engages; always false with the incompressible fluid; a condition of the parameters, constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="strut.A_p strut.V_2 strut.d_2 strut.fluid"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="strut.rk4_beyond_stability" valueReference="522" causality="output" variability="discrete" initial="calculated"
      description="True when the compressible strut is integrated with solver.method = rk4 and a step solver.h_rk4 above its explicit stability limit min(2.785/lambda, 2.828/omega): lambda = beta G (1/V_1 + 1/V_2) the laminar pressure equalisation through the orifice (G = n C_d A_o sqrt(2/rho)/sqrt(dp_laminar), eq. 2.42, note N5), omega = sqrt(beta A_fp^2/(V_2 M_fp)) the floating piston on the oil: the chamber pressures chatter near flow reversals and results can be wrong by percents; always false with the incompressible fluid or the adaptive method; constant over the run (also a warning at initialization)">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="solver.h_rk4 solver.method spring strut.A_o strut.A_p strut.C_d strut.M_fp strut.V_1 strut.V_2 strut.alpha strut.beta strut.dp_laminar strut.fluid strut.n_orifices strut.rho"/></Tool></Annotations>
    </ScalarVariable>

    <!-- Isolator rig -->
    <ScalarVariable name="M" valueReference="301" causality="parameter" variability="fixed"
      description="M: isolator mass carried by the strut (eqs. 2.1, 2.38)">
      <Real unit="kg" start="500" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="spring" valueReference="302" causality="parameter" variability="fixed"
      description="Suspension spring: the hydropneumatic strut, or the linear-spring comparator of Ch. 3.5 (eqs. 3.24-3.26); codes: hydropneumatic = 1, linear = 2">
      <Integer start="1" min="1" max="2"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="Spring"/></Tool></Annotations>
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
    <ScalarVariable name="z_o" valueReference="401" causality="input" variability="continuous"
      description="z_o: base displacement from static equilibrium, upward positive (used when excitation.kind = input); range [-10, 10] m">
      <Real unit="m" displayUnit="mm" start="0" min="-10" max="10"/>
    </ScalarVariable>
    <ScalarVariable name="v_o" valueReference="402" causality="input" variability="continuous"
      description="Base velocity dz_o/dt (used when excitation.kind = input); range [-20, 20] m/s">
      <Real unit="m/s" start="0" min="-20" max="20"/>
    </ScalarVariable>
    <ScalarVariable name="a_o" valueReference="403" causality="input" variability="continuous"
      description="Base acceleration d2z_o/dt2 (used when excitation.kind = input); drives the floating-piston inertia (eq. 2.36); range [-1e4, 1e4] m/s2 (about 1000 g)">
      <Real unit="m/s2" start="0" min="-10000" max="10000"/>
    </ScalarVariable>
    <ScalarVariable name="z_p" valueReference="501" causality="output" variability="continuous" initial="calculated"
      description="z_p: displacement of the isolator mass from static equilibrium, upward positive">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="v_p" valueReference="502" causality="output" variability="continuous" initial="calculated"
      description="Velocity of the isolator mass, upward positive">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="a_p" valueReference="503" causality="output" variability="continuous" initial="calculated"
      description="Acceleration of the isolator mass, upward positive (eq. 2.38)">
      <Real unit="m/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="z_o v_o a_o" parameters="M excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0 spring strut.A_o strut.A_p strut.C_d strut.F_cf strut.F_f strut.K_s strut.M_fp strut.P_at strut.P_g1 strut.V_g1 strut.alpha strut.d_1 strut.d_2 strut.dv_p strut.fluid strut.gamma strut.n_orifices strut.rho"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="z_base" valueReference="504" causality="output" variability="continuous" initial="calculated"
      description="Base displacement actually applied (excitation or input z_o), upward positive">
      <Real unit="m" displayUnit="mm"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="z_o" parameters="excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="v_base" valueReference="505" causality="output" variability="continuous" initial="calculated"
      description="Base velocity actually applied">
      <Real unit="m/s"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="v_o" parameters="excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="a_base" valueReference="506" causality="output" variability="continuous" initial="calculated"
      description="Base acceleration actually applied">
      <Real unit="m/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="a_o" parameters="excitation.Z excitation.f excitation.kind excitation.nu excitation.omega_o excitation.t_0"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="excitation.beyond_travel" valueReference="507" causality="output" variability="discrete" initial="calculated"
      description="True when the analytic excitation's amplitude exceeds the strut's travel between its stops, |excitation.Z| &gt; strut.d_1 + strut.d_2 (eq. 2.18): the strut cannot follow it and the response is set by the bump stops, outside the model's validity; a condition of the parameters, constant over the run (also a warning at initialization); false for excitation.kind = input">
      <Boolean/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="excitation.Z excitation.kind strut.d_1 strut.d_2"/></Tool></Annotations>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
