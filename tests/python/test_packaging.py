"""Packaging-level checks of every FMU: the archive, the modelDescription, the binary's exports
and the generated documentation, as strict importers would check them."""

import html
import pathlib
import shutil
import subprocess
import sys
import zipfile

import fmpy.ssp.ssd
import pytest
from conftest import IDENTIFIERS, SYSTEMS, binary_name, fmu_path, model_description_root, ssp_path
from fmpy import read_model_description
from fmpy.validation import validate_fmu
from lxml import etree

SSD = "{http://ssp-standard.org/SSP1/SystemStructureDescription}"

#: Every function of the FMI 2.0 common and co-simulation API (FMI 2.0.x, sections 2.1 and 4.2).
FMI2_CS_FUNCTIONS = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
]

#: The public interface of issue 2 (names are the interface: a rename must fail here).
STRUT_SHARED = [
    "strut.A_p",
    "strut.alpha",
    "strut.M_fp",
    "strut.rho",
    "strut.n_orifices",
    "strut.C_d",
    "strut.A_o",
    "strut.F_f",
    "strut.F_cf",
    "strut.dv_p",
    "strut.P_g1",
    "strut.V_g1",
    "strut.gamma",
    "strut.P_at",
    "strut.K_s",
    "strut.d_1",
    "strut.d_2",
    "strut.fluid",
    "strut.beta",
    "strut.V_1",
    "strut.V_2",
    "strut.dp_laminar",
    "strut.p_gas",
    "strut.p_1",
    "strut.p_2",
    "strut.Q_orifice",
    "strut.V_gas",
    "strut.z_fp",
    "strut.F",
    "strut.F_spring",
    "strut.F_damping",
    "strut.F_friction",
    "strut.F_bumpstop",
    "strut.s",
    "strut.v",
    "strut.cavitation",
    "strut.stop_beyond_gas",
    "strut.precharge_above_static",
    "strut.chamber_1_can_empty",
    "strut.chamber_2_can_empty",
    "strut.rk4_beyond_stability",
    "solver.method",
    "solver.h_rk4",
    "solver.h_max",
    "solver.max_evaluations",
]
INTERFACE = {
    # The input extrapolation selector of issue 9's coupling study.
    "HydropneumaticStrut": STRUT_SHARED + ["s", "v", "a", "F_static", "F_dyn", "input_extrapolation"],
    "HydropneumaticIsolator": STRUT_SHARED
    + [
        "M",
        "spring",
        "excitation.kind",
        "excitation.Z",
        "excitation.nu",
        "excitation.omega_o",
        "excitation.f",
        "excitation.t_0",
        "z_o",
        "v_o",
        "a_o",
        "z_p",
        "v_p",
        "a_p",
        "z_base",
        "v_base",
        "a_base",
        "excitation.beyond_travel",
    ],
    # The isolator's mass alone (issue 9): its excitation group, the strut force in, the strut's
    # motion and the body's (named as the isolator names them) out.
    "SprungMass": [
        "M",
        "excitation.kind",
        "excitation.Z",
        "excitation.nu",
        "excitation.omega_o",
        "excitation.f",
        "excitation.t_0",
        "F",
        "z_o",
        "v_o",
        "a_o",
        "z_p",
        "v_p",
        "a_p",
        "z_base",
        "v_base",
        "a_base",
        "s",
        "v",
        "a",
        "F_extrapolation",
    ],
}


def _stations(*patterns: str) -> list:
    return [p.format(i=i) for p in patterns for i in range(1, 6)]


#: The public interface of issue 3; `strut.F_static` is the static strut force of the chosen
#: sizing (a calculated parameter).
INTERFACE["TrackedVehicle"] = [
    "hull.M_h",
    "hull.J_h",
    "hull.L_cg",
    "hull.H_cg",
    "hull.H_s",
    *_stations("station[{i}].L", "station[{i}].L_s", "wheel[{i}].m_w", "station[{i}].kind"),
    "arm.R",
    "arm.r_s",
    "arm.theta_o",
    "arm.lambda",
    "arm.zeta",
    "track.L_sp",
    "track.L_ID",
    "track.K_w",
    "track.K_p",
    "track.mu_s",
    "track.mu_w",
    "track.mu_ID",
    "torsion_bar.K_t",
    "torsion_bar.K_t_stop",
    "torsion_bar.theta_b",
    "damper.C_bleed_compression",
    "damper.C_bleed_extension",
    "damper.C_blowoff_compression",
    "damper.C_blowoff_extension",
    "damper.v_break",
    *[
        n
        for n in STRUT_SHARED
        if n.startswith("solver.")
        or n
        in (
            "strut.A_p",
            "strut.alpha",
            "strut.M_fp",
            "strut.rho",
            "strut.n_orifices",
            "strut.C_d",
            "strut.A_o",
            "strut.F_f",
            "strut.F_cf",
            "strut.dv_p",
            "strut.P_g1",
            "strut.V_g1",
            "strut.gamma",
            "strut.P_at",
            "strut.K_s",
            "strut.d_1",
            "strut.d_2",
            "strut.fluid",
            "strut.beta",
            "strut.V_1",
            "strut.V_2",
            "strut.dp_laminar",
        )
    ],
    "strut.sizing",
    "strut.F_static",
    "terrain.kind",
    "terrain.r_B",
    "terrain.x_o",
    "terrain.Y",
    "terrain.f",
    "terrain.t_ramp",
    "terrain.iso_class",
    "terrain.Gd_n0",
    "terrain.w",
    "terrain.n_min",
    "terrain.n_max",
    "terrain.seed",
    "terrain.n_harmonics",
    "terrain.l_contact",
    "terrain.x_start",
    "terrain.file",
    "terrain.interpolation",
    "v_x",
    *_stations("y_R[{i}]", "station[{i}].u_orifice"),
    "y_h",
    "v_h",
    "a_h",
    "phi_h",
    "omega_h",
    "alpha_h",
    "x",
    *_stations(
        "wheel[{i}].y",
        "wheel[{i}].v",
        "wheel[{i}].y_R",
        "station[{i}].theta",
        "station[{i}].s",
        "station[{i}].F",
        "station[{i}].p_gas",
        "station[{i}].p_1",
        "station[{i}].p_2",
        "station[{i}].Q_orifice",
        "station[{i}].cavitation",
        "station[{i}].large_angle",
        "station[{i}].stop_beyond_gas",
        "station[{i}].precharge_above_static",
        "station[{i}].chamber_1_can_empty",
        "station[{i}].chamber_2_can_empty",
        "station[{i}].v",
        "station[{i}].v_mount",
    ),
    "driver.L",
    "driver.H",
    "driver.v_z",
    "driver.a_z",
    "driver.a_x",
    "ride.a_wz",
    "ride.a_wz_rms",
    "ride.a_wz_overall",
    "ride.mtvv_z",
    "ride.vdv_z",
    "ride.alpha_we_overall",
]

#: The companion FMUs of issue 9.
INTERFACE["Driveline"] = [
    "solver.method",
    "solver.h_rk4",
    "solver.h_max",
    "solver.max_evaluations",
    "M",
    "F_max",
    "P_max",
    "v_eps",
    "f_r",
    "grade",
    "C_d_A",
    "rho_air",
    "mode",
    "v_0",
    "schedule.v_target",
    "schedule.a_ref",
    "schedule.t_start",
    "controller.k_p",
    "controller.k_i",
    "throttle_command",
    "v_x",
    "x",
    "a_x",
    "F_tractive",
    "F_resistance",
    "throttle",
    "v_ref",
]
INTERFACE["SkyhookController"] = [
    "mode",
    "variant",
    "c_sky",
    "c_gnd",
    "alpha",
    "C_v",
    "u_min",
    "u_max",
    *_stations(
        "station[{i}].v", "station[{i}].v_mount", "wheel[{i}].v", "station[{i}].u_orifice", "station[{i}].F_request"
    ),
]

#: Thesis equations each FMU's documentation page must cite (those its model implements).
CITED_EQUATIONS = {
    "HydropneumaticStrut": ["2.5", "2.7", "2.18", "2.33"],
    "HydropneumaticIsolator": ["2.5", "2.7", "2.18", "2.33"],
    "TrackedVehicle": ["2.5", "2.7", "2.18", "2.33"],
    "Driveline": ["2.16", "Table 4.1", "Ch. 6.4"],
    "SkyhookController": ["3.9", "Karnopp", "Goncalves"],
    "SprungMass": ["2.15", "2.38", "3.5", "3.6"],
    "RoadProfile": ["N18", "N19", "ISO 8608"],
}

#: The road-profile generator: the vehicle's terrain group, its contact points and outputs.
INTERFACE["RoadProfile"] = [
    "x_source",
    *_stations("offset[{i}]"),
    "terrain.kind",
    "terrain.r_B",
    "terrain.x_o",
    "terrain.Y",
    "terrain.f",
    "terrain.iso_class",
    "terrain.Gd_n0",
    "terrain.w",
    "terrain.n_min",
    "terrain.n_max",
    "terrain.seed",
    "terrain.n_harmonics",
    "terrain.l_contact",
    "terrain.x_start",
    "terrain.file",
    "terrain.interpolation",
    "v_x",
    "x",
    *_stations("y_R[{i}]", "dy_R[{i}]"),
]


def test_fmpy_validation_finds_no_problem(fmu):
    assert validate_fmu(str(fmu)) == []


def fmutool() -> str:
    """The fmutool script of the venv running the tests (else the one on PATH)."""
    beside = pathlib.Path(sys.executable).parent / "fmutool"
    found = str(beside) if beside.exists() else shutil.which("fmutool")
    assert found, "fmutool (fmu-manipulation-toolbox) is not installed"
    return found


def test_fmutool_check_passes(fmu):
    run = subprocess.run([fmutool(), "-input", str(fmu), "-check"], capture_output=True, text=True)
    output = run.stdout + run.stderr
    assert run.returncode == 0, output
    # Both checkers must have run and passed (a CLI that skipped -check would also exit 0).
    assert "compliant with FMI-2.0" in output, output
    assert "No semantic error" in output, output


def test_archive_holds_exactly_the_fmu_files(fmu):
    identifier = fmu.stem
    with zipfile.ZipFile(fmu) as z:
        assert z.testzip() is None
        names = set(z.namelist())
    assert names == {"modelDescription.xml", binary_name(identifier), "documentation/index.html"}


def test_model_description_declares_the_public_interface(fmu):
    md = read_model_description(str(fmu))
    names = [v.name for v in md.modelVariables]
    assert sorted(names) == sorted(INTERFACE[fmu.stem])
    assert md.fmiVersion == "2.0"
    assert md.coSimulation.modelIdentifier == fmu.stem
    assert md.modelExchange is None
    assert md.guid.startswith("{") and md.guid.endswith("}") and len(md.guid) == 38


CAPABILITIES = {
    "canHandleVariableCommunicationStepSize": "true",
    "canGetAndSetFMUstate": "true",
    "canSerializeFMUstate": "true",
    "canInterpolateInputs": "true",
    "maxOutputDerivativeOrder": "1",
    "canNotUseMemoryManagementFunctions": "true",
    "canBeInstantiatedOnlyOncePerProcess": "false",
    "needsExecutionTool": "false",
}


def test_capability_flags_are_declared(fmu):
    # Read the attribute text itself: fmpy defaults a missing flag to false.
    cs = model_description_root(fmu).find("CoSimulation")
    assert cs is not None
    declared = {k: cs.get(k) for k in CAPABILITIES}
    assert declared == CAPABILITIES


def test_model_structure_lists_every_output(fmu):
    root = model_description_root(fmu)
    variables = root.find("ModelVariables").findall("ScalarVariable")
    outputs = [i + 1 for i, v in enumerate(variables) if v.get("causality") == "output"]
    structure = root.find("ModelStructure")
    listed = [int(u.get("index")) for u in structure.find("Outputs").findall("Unknown")]
    initial = [int(u.get("index")) for u in structure.find("InitialUnknowns").findall("Unknown")]
    calculated = [i + 1 for i, v in enumerate(variables) if v.get("causality") == "calculatedParameter"]
    assert listed == outputs
    # Every output is initial="calculated"; calculated parameters are initial unknowns too.
    assert initial == sorted(outputs + calculated)


def defined_symbols(library: pathlib.Path) -> set:
    assert shutil.which("nm"), "binutils' nm is needed to list the exported symbols"
    run = subprocess.run(["nm", "-D", "--defined-only", str(library)], capture_output=True, text=True, check=True)
    return {line.split()[-1] for line in run.stdout.splitlines() if line.strip()}


def extract_binary(fmu: pathlib.Path, tmp_path: pathlib.Path) -> pathlib.Path:
    with zipfile.ZipFile(fmu) as z:
        return pathlib.Path(z.extract(binary_name(fmu.stem), tmp_path))


def test_binary_exports_every_fmi2_cs_function(fmu, tmp_path):
    symbols = defined_symbols(extract_binary(fmu, tmp_path))
    missing = [f for f in FMI2_CS_FUNCTIONS if f not in symbols]
    assert missing == []


def test_binary_carries_the_guid_of_its_model_description(fmu, tmp_path):
    # The XML is generated by the (debug) build that runs xtask, the binary by the release build:
    # the instantiate check only works if both builds derived the same GUID.
    guid = model_description_root(fmu).get("guid")
    assert guid.encode() in extract_binary(fmu, tmp_path).read_bytes()


def test_every_fmu_shares_one_binary():
    binaries = []
    for identifier in IDENTIFIERS:
        with zipfile.ZipFile(fmu_path(identifier)) as z:
            binaries.append(z.read(binary_name(identifier)))
    assert all(b == binaries[0] for b in binaries)


def test_documentation_lists_every_variable(fmu):
    with zipfile.ZipFile(fmu) as z:
        page = z.read("documentation/index.html").decode("utf-8")
    md = read_model_description(str(fmu))
    assert page.startswith("<!DOCTYPE html>")
    assert md.guid in page
    for v in md.modelVariables:
        cell = f'<td class="name">{html.escape(v.name)}</td>'
        assert page.count(cell) == 1, f"{v.name} not listed once in documentation/index.html"
        if v.description:
            assert v.description in html.unescape(page), v.name
    # The thesis equations (and papers) the model implements are cited.
    for eq in CITED_EQUATIONS[fmu.stem]:
        assert eq in page, eq


@pytest.fixture(params=sorted(SYSTEMS))
def ssp(request) -> pathlib.Path:
    return ssp_path(request.param)


def test_ssp_archive_holds_the_ssd_and_exactly_its_fmus(ssp):
    with zipfile.ZipFile(ssp) as z:
        assert z.testzip() is None
        names = set(z.namelist())
        fmus = {n: z.read(n) for n in names if n.startswith("resources/")}
    assert names == {"SystemStructure.ssd"} | {f"resources/{i}.fmu" for i in SYSTEMS[ssp.stem]}
    # The very FMUs of dist/, not stale copies.
    for name, data in fmus.items():
        assert data == fmu_path(pathlib.PurePosixPath(name).stem).read_bytes(), name


def test_ssd_is_valid_against_the_ssp_1_0_schema(ssp):
    # The SSP 1.0 schema files fmpy ships (SystemStructureDescription.xsd imports the common and
    # parameter-value schemas beside it); fmpy's ssp reader then loads the system.
    schema_dir = pathlib.Path(fmpy.ssp.ssd.__file__).with_name("schema")
    schema = etree.XMLSchema(etree.parse(str(schema_dir / "SystemStructureDescription.xsd")))
    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    assert schema.validate(root), "\n".join(str(e) for e in schema.error_log)
    assert root.get("version") == "1.0"
    ssd = fmpy.ssp.ssd.read_ssd(str(ssp), validate=True)
    assert sorted(c.name for c in ssd.system.elements) == sorted(c.get("name") for c in root.iter(SSD + "Component"))


def test_ssd_connects_outputs_to_inputs_of_the_packaged_fmus(ssp):
    # Every connection runs from an output to an input of the FMU each component names, with the
    # same FMI type on both ends.
    with zipfile.ZipFile(ssp) as z:
        root = etree.fromstring(z.read("SystemStructure.ssd"))
    variables = {}
    for c in root.iter(SSD + "Component"):
        md = read_model_description(str(fmu_path(pathlib.PurePosixPath(c.get("source")).stem)))
        variables[c.get("name")] = {v.name: v for v in md.modelVariables}
    connections = list(root.iter(SSD + "Connection"))
    assert connections
    for x in connections:
        a = variables[x.get("startElement")][x.get("startConnector")]
        b = variables[x.get("endElement")][x.get("endConnector")]
        assert (a.causality, b.causality) == ("output", "input"), (a.name, b.name)
        assert a.type == b.type
