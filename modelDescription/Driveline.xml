<?xml version="1.0" encoding="UTF-8"?>
<!--
  Hand-written FMI 2.0 model description of the longitudinal driveline of the tracked vehicle: the single source of truth of this FMU's
  interface. build.rs validates it, adds the guid, generationTool and the derived ModelStructure,
  and generates the Rust tables from it. Do not write guid or ModelStructure here.
  Value references: 30-33 solver parameters, 301+ model parameters, 401+ inputs, 501+ outputs.
-->
<fmiModelDescription
  fmiVersion="2.0"
  modelName="Driveline"
  description="Longitudinal dynamics of the tracked vehicle (a point mass on a grade): power-limited tractive force from a throttle input or a PI speed controller tracking a speed schedule, rolling resistance, grade and aerodynamic drag; its output v_x drives the TrackedVehicle FMU's v_x input"
  author="hydropneumatic contributors"
  version="0.1.0"
  license="MIT"
  variableNamingConvention="structured">

  <CoSimulation
    modelIdentifier="Driveline"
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
    <Unit name="m"><BaseUnit m="1"/></Unit>
    <Unit name="m/s"><BaseUnit m="1" s="-1"/><DisplayUnit name="km/h" factor="3.6"/></Unit>
    <Unit name="m/s2"><BaseUnit m="1" s="-2"/><DisplayUnit name="g" factor="0.1019367991845056"/></Unit>
    <Unit name="kg"><BaseUnit kg="1"/></Unit>
    <Unit name="N"><BaseUnit kg="1" m="1" s="-2"/><DisplayUnit name="kN" factor="0.001"/></Unit>
    <Unit name="W"><BaseUnit kg="1" m="2" s="-3"/><DisplayUnit name="kW" factor="0.001"/></Unit>
    <Unit name="m2"><BaseUnit m="2"/></Unit>
    <Unit name="kg/m3"><BaseUnit kg="1" m="-3"/></Unit>
    <Unit name="rad"><BaseUnit rad="1"/><DisplayUnit name="deg" factor="57.29577951308232"/></Unit>
    <Unit name="s"><BaseUnit s="1"/><DisplayUnit name="ms" factor="1000"/></Unit>
    <Unit name="s/m"><BaseUnit m="-1" s="1"/></Unit>
    <Unit name="1/m"><BaseUnit m="-1"/></Unit>
  </UnitDefinitions>

  <TypeDefinitions>
    <SimpleType name="SolverMethod" description="Internal integrator">
      <Enumeration>
        <Item name="adaptive" value="1" description="Error-controlled integrator, relative tolerance from the experiment"/>
        <Item name="rk4" value="2" description="Fixed-step classical Runge-Kutta of order 4 with step solver.h_rk4"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="DrivelineMode" description="Where the throttle comes from">
      <Enumeration>
        <Item name="throttle_input" value="1" description="Throttle from the input throttle_command"/>
        <Item name="speed_control" value="2" description="PI speed controller tracking the speed schedule (ramp from v_0 to schedule.v_target at schedule.a_ref)"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>

  <LogCategories>
    <Category name="logStatusError" description="Errors: invalid parameters or inputs, illegal call sequences, failed steps"/>
    <Category name="logStatusWarning" description="Warnings: suspicious but legal settings"/>
    <Category name="logEvents" description="Noteworthy moments of a run"/>
    <Category name="logAll" description="Every message, including verbose diagnostics of each call"/>
  </LogCategories>

  <!-- From rest to the thesis's bump speed 6.94 m/s (Ch. 6.4) and holding it -->
  <DefaultExperiment startTime="0" stopTime="20" tolerance="1e-6" stepSize="0.01"/>

  <ModelVariables>
    <!-- Solver parameters -->
    <ScalarVariable name="solver.method" valueReference="30" causality="parameter" variability="fixed"
      description="Internal integrator: adaptive (error-controlled Dormand-Prince 5(4), tolerance from the experiment) or rk4 (fixed step solver.h_rk4); codes: adaptive = 1, rk4 = 2">
      <Integer start="1" min="1" max="2"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="SolverMethod"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="solver.h_rk4" valueReference="31" causality="parameter" variability="fixed"
      description="Internal step of the fixed-step RK4 integrator (solver.method = rk4); the last step before a communication point is shortened to land on it">
      <Real unit="s" displayUnit="ms" start="1e-3" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.h_max" valueReference="32" causality="parameter" variability="fixed"
      description="Largest internal step of the adaptive integrator (solver.method = adaptive); the schedule's ramp start and end are landed on whatever the cap">
      <Real unit="s" displayUnit="ms" start="0.1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.max_evaluations" valueReference="33" causality="parameter" variability="fixed"
      description="Work budget of one fmi2DoStep: at most this many evaluations of the model's right-hand side (an RK4 step counts 4, a Dormand-Prince step 6). A step needing more is refused with fmi2Discard and a message saying why (see docs/fmi-layer.md)">
      <Integer start="100000" min="1"/>
    </ScalarVariable>

    <!-- Vehicle and drive -->
    <ScalarVariable name="M" valueReference="301" causality="parameter" variability="fixed"
      description="M: total vehicle mass; default the thesis vehicle's hull mass M_h = 8869 kg plus its five road wheels, 5 x 227 kg (TrackedVehicle hull.M_h, wheel[i].m_w; Table 4.1)">
      <Real unit="kg" start="10004" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="F_max" valueReference="302" causality="parameter" variability="fixed"
      description="F_max: largest tractive force at the sprockets (adhesion or transmission limit), below the corner speed P_max/F_max; default 50 kN, about half the vehicle's weight">
      <Real unit="N" displayUnit="kN" start="50000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="P_max" valueReference="303" causality="parameter" variability="fixed"
      description="P_max: power at the sprockets; the tractive force is P_max/v above the corner speed (ideal power-limited traction, Wong, Theory of Ground Vehicles, Ch. 3); default 120 kW">
      <Real unit="W" displayUnit="kW" start="120000" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="v_eps" valueReference="304" causality="parameter" variability="fixed"
      description="v_eps: small speed, the floor of the speed in P_max/max(|v|, v_eps) and the width of the band over which the rolling resistance grows linearly from zero at rest">
      <Real unit="m/s" start="0.01" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="f_r" valueReference="305" causality="parameter" variability="fixed"
      description="f_r: coefficient of motion (rolling) resistance of the tracks on firm ground: resistance f_r M g cos(grade) (Wong, Theory of Ground Vehicles, tracked vehicles' motion resistance); default 0.03">
      <Real start="0.03" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="grade" valueReference="306" causality="parameter" variability="fixed"
      description="theta: road grade angle, positive uphill; grade resistance M g sin(theta) (a grade of p percent is atan(p/100))">
      <Real unit="rad" displayUnit="deg" start="0" min="-1.5" max="1.5"/>
    </ScalarVariable>
    <ScalarVariable name="C_d_A" valueReference="307" causality="parameter" variability="fixed"
      description="C_d A: aerodynamic drag area; drag 0.5 rho_air C_d A v|v|; default 0 (no drag: below 1 percent of the rolling resistance at the thesis's speeds)">
      <Real unit="m2" start="0" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="rho_air" valueReference="308" causality="parameter" variability="fixed"
      description="rho_air: air density (ISA sea level)">
      <Real unit="kg/m3" start="1.225" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="mode" valueReference="309" causality="parameter" variability="fixed"
      description="Throttle source: the input throttle_command, or the PI speed controller tracking the speed schedule; codes: throttle_input = 1, speed_control = 2">
      <Integer start="2" min="1" max="2"/>
      <Annotations><Tool name="hydropneumatic"><Items enumeration="DrivelineMode"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="v_0" valueReference="310" causality="parameter" variability="fixed"
      description="v_0: forward speed at the start time, and where the speed schedule's ramp starts">
      <Real unit="m/s" displayUnit="km/h" start="0" min="-30" max="30"/>
    </ScalarVariable>
    <ScalarVariable name="schedule.v_target" valueReference="311" causality="parameter" variability="fixed"
      description="v_target: speed the schedule ramps to and holds (mode = speed_control); default the thesis's bump speed 6.94 m/s (25 km/h, Ch. 6.4)">
      <Real unit="m/s" displayUnit="km/h" start="6.94" min="-30" max="30"/>
    </ScalarVariable>
    <ScalarVariable name="schedule.a_ref" valueReference="312" causality="parameter" variability="fixed"
      description="a_ref: rate of the schedule's ramp from v_0 to v_target">
      <Real unit="m/s2" start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="schedule.t_start" valueReference="313" causality="parameter" variability="fixed"
      description="t_start: time at which the schedule's ramp starts (the reference is v_0 before)">
      <Real unit="s" start="0"/>
    </ScalarVariable>
    <ScalarVariable name="controller.k_p" valueReference="314" causality="parameter" variability="fixed"
      description="k_p: proportional gain of the PI speed controller, throttle per unit speed error">
      <Real unit="s/m" start="1" min="0"/>
    </ScalarVariable>
    <ScalarVariable name="controller.k_i" valueReference="315" causality="parameter" variability="fixed"
      description="k_i: integral gain of the PI speed controller (integral time T_i = k_p/k_i, also the back-calculation anti-windup's tracking time)">
      <Real unit="1/m" start="0.5" min="0"/>
    </ScalarVariable>

    <!-- Input -->
    <ScalarVariable name="throttle_command" valueReference="401" causality="input" variability="continuous"
      description="Throttle (mode = throttle_input): fraction of the tractive-force limit, negative brakes (four-quadrant drive); range [-1, 1]">
      <Real start="0" min="-1" max="1"/>
    </ScalarVariable>

    <!-- Outputs -->
    <ScalarVariable name="v_x" valueReference="501" causality="output" variability="continuous" initial="calculated"
      description="Forward speed: connect to TrackedVehicle v_x">
      <Real unit="m/s" displayUnit="km/h"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="v_0"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="x" valueReference="502" causality="output" variability="continuous" initial="calculated"
      description="Distance travelled from the start">
      <Real unit="m"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters=""/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="a_x" valueReference="503" causality="output" variability="continuous" initial="calculated"
      description="Forward acceleration dv_x/dt = (F_tractive - F_resistance)/M">
      <Real unit="m/s2"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="throttle_command" parameters="F_max M grade mode v_0"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="F_tractive" valueReference="504" causality="output" variability="continuous" initial="calculated"
      description="F_t: tractive force, throttle min(F_max, P_max/max(|v_x|, v_eps))">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="throttle_command" parameters="F_max mode"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="F_resistance" valueReference="505" causality="output" variability="continuous" initial="calculated"
      description="Sum of the rolling resistance, grade resistance and aerodynamic drag">
      <Real unit="N" displayUnit="kN"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="grade v_0"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="throttle" valueReference="506" causality="output" variability="continuous" initial="calculated"
      description="Applied throttle in [-1, 1]: the clamped input, or the speed controller's command">
      <Real/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="throttle_command" parameters="mode"/></Tool></Annotations>
    </ScalarVariable>
    <ScalarVariable name="v_ref" valueReference="507" causality="output" variability="continuous" initial="calculated"
      description="Reference speed of the schedule (mode = speed_control; equal to v_x in mode throttle_input)">
      <Real unit="m/s" displayUnit="km/h"/>
      <Annotations><Tool name="hydropneumatic"><Feedthrough inputs="" parameters="v_0"/></Tool></Annotations>
    </ScalarVariable>
  </ModelVariables>
</fmiModelDescription>
