"""Fixtures locating the packaged FMUs (``cargo xtask dist`` writes them to ``dist/``)."""

import os
import pathlib
import xml.etree.ElementTree as ET
import zipfile

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
DIST = pathlib.Path(os.environ.get("HYDROPNEUMATIC_DIST", ROOT / "dist"))

#: Every FMU the project ships.
IDENTIFIERS = ("HydropneumaticStrut", "HydropneumaticIsolator", "TrackedVehicle")


def fmu_path(identifier: str) -> pathlib.Path:
    path = DIST / f"{identifier}.fmu"
    if not path.is_file():
        pytest.fail(f"{path} is missing: run `cargo xtask dist` first")
    return path


@pytest.fixture(params=IDENTIFIERS)
def fmu(request) -> pathlib.Path:
    """Each packaged FMU in turn."""
    return fmu_path(request.param)


@pytest.fixture
def strut_fmu() -> pathlib.Path:
    return fmu_path("HydropneumaticStrut")


@pytest.fixture
def isolator_fmu() -> pathlib.Path:
    return fmu_path("HydropneumaticIsolator")


def model_description_root(fmu: pathlib.Path) -> ET.Element:
    """The root element of the modelDescription.xml inside ``fmu``."""
    with zipfile.ZipFile(fmu) as z:
        return ET.fromstring(z.read("modelDescription.xml"))


def binary_name(identifier: str) -> str:
    """Path of the Linux shared library inside the FMU."""
    return f"binaries/linux64/{identifier}.so"
