"""The FMU's parameters and metadata as a partner's tool sees them in fmpy:
formula parameters are calculatedParameters that follow their sources and
refuse to be set (naming their formula), the declared min/max are what
fmi2SetReal enforces, every Real has a unit, the metadata attributes are
filled, and the documentation stands alone."""
import re
import shutil
import zipfile
from ctypes import byref

import numpy as np
import pytest
from fmpy import extract, read_model_description
from fmpy.fmi2 import (FMU2Slave, fmi2CallbackAllocateMemoryTYPE, fmi2CallbackFreeMemoryTYPE,
                       fmi2CallbackFunctions, fmi2CallbackLoggerTYPE)
from fmpy.validation import validate_fmu

try:
    from fmpy.fmi2 import calloc, free
except ImportError:  # pragma: no cover - older fmpy
    from fmpy import calloc, free
from fmpy.logging import addLoggerProxy


class Host:
    """An fmpy slave whose logger keeps (status, category, message)."""

    def __init__(self, path, name="metadata"):
        self.md = read_model_description(path)
        self.unzip = extract(path)
        self.vr = {v.name: v.valueReference for v in self.md.modelVariables}
        self.messages = []

        def logger(env, instance, status, category, message):
            self.messages.append((status, category.decode(), message.decode()))

        cb = fmi2CallbackFunctions()
        cb.logger = fmi2CallbackLoggerTYPE(logger)
        cb.allocateMemory = fmi2CallbackAllocateMemoryTYPE(calloc)
        cb.freeMemory = fmi2CallbackFreeMemoryTYPE(free)
        addLoggerProxy(byref(cb))
        self.callbacks = cb
        self.s = FMU2Slave(guid=self.md.guid, unzipDirectory=self.unzip,
                           modelIdentifier=self.md.coSimulation.modelIdentifier, instanceName=name)
        self.s.instantiate(callbacks=cb)

    def initialization_mode(self):
        """Where FMI 2.0 lets a host both set parameters and read values."""
        self.s.setupExperiment(startTime=0.0)
        self.s.enterInitializationMode()

    def get(self, name):
        return self.s.getReal([self.vr[name]])[0]

    def set(self, name, value):
        self.s.setReal([self.vr[name]], [value])

    def close(self):
        self.s.freeInstance()
        shutil.rmtree(self.unzip, ignore_errors=True)


def test_the_coach_validates(export):
    assert validate_fmu(export("manchester-coach")) == []


def test_axle_load_follows_the_masses(export):
    """W = "(mb + 2*mf + 4*m)*9.81/4" in the coach's file: after mb = 48 000 kg
    the FMU reads W from the formula, by hand (48 000 + 2·2615 + 4·1813)·9.81/4
    = 148 332.105 N, with mf and m as the FMU holds them."""
    h = Host(export("manchester-coach"))
    try:
        md_w = next(v for v in h.md.modelVariables if v.name == "W")
        assert md_w.causality == "calculatedParameter" and md_w.start is None
        h.initialization_mode()
        mf, m = h.get("mf"), h.get("m")
        assert (mf, m) == (2615.0, 1813.0)
        assert h.get("W") == pytest.approx((32000.0 + 2 * mf + 4 * m) * 9.81 / 4, rel=1e-15)
        h.set("mb", 48000.0)
        by_hand = (48000.0 + 2 * mf + 4 * m) * 9.81 / 4
        assert by_hand == pytest.approx(148332.105, abs=1e-6)
        # Before initialisation ends …
        assert h.get("W") == pytest.approx(by_hand, rel=1e-15)
        h.s.exitInitializationMode()
        # … and after it, when the model was built with it.
        assert h.get("W") == pytest.approx(by_hand, rel=1e-15)
        h.s.doStep(currentCommunicationPoint=0.0, communicationStepSize=1e-3)
        assert np.isfinite(h.get("wheelset[1].y"))
        # After fmi2Reset the formula still stands: a new mb gives a new W
        # in the model (read back after initialisation, when the model has
        # been rebuilt from the description), by hand again.
        h.s.reset()
        h.initialization_mode()
        h.set("mb", 40000.0)
        h.s.exitInitializationMode()
        assert h.get("W") == pytest.approx((40000.0 + 2 * mf + 4 * m) * 9.81 / 4, rel=1e-15)
    finally:
        h.close()


def test_setting_a_calculated_parameter_is_refused_with_its_formula(export):
    h = Host(export("manchester-coach"))
    try:
        with pytest.raises(Exception, match="fmi2SetReal"):
            h.set("W", 100000.0)
        status, category, text = h.messages[-1]
        assert (status, category) == (3, "logStatusError")
        for part in ["'W'", "calculated parameter", "(mb + 2*mf + 4*m)*9.81/4"]:
            assert part in text, text
        # The independent ones stay settable (after fmi2Reset leaves the error state).
        h.s.reset()
        h.initialization_mode()
        h.set("mb", 30000.0)
        assert h.get("mb") == 30000.0
        assert h.get("W") == pytest.approx((30000.0 + 2 * 2615.0 + 4 * 1813.0) * 9.81 / 4, rel=1e-15)
    finally:
        h.close()


def _bounded(md):
    return [v for v in md.modelVariables
            if v.type == "Real" and v.causality in ("parameter", "input") and (v.min is not None or v.max is not None)]


def test_declared_ranges_are_what_fmi2SetReal_enforces(export):
    """For every input and parameter of the coach with a min or max in the XML
    (read by fmpy): the bound itself is accepted, the next double beyond it is
    refused with fmi2Error."""
    path = export("manchester-coach")
    h = Host(path)
    try:
        h.initialization_mode()
        bounded = _bounded(h.md)
        names = {v.name for v in bounded}
        # The speed, the track inputs, masses and stiffnesses carry ranges.
        assert {"V", "track.y0", "track.cant", "mb", "m", "I"} <= names, sorted(names)
        for v in bounded:
            for bound, outward in ((v.min, -np.inf), (v.max, np.inf)):
                if bound is None:
                    continue
                b = float(bound)
                h.set(v.name, b)
                assert h.get(v.name) == b, v.name
                with pytest.raises(Exception, match="fmi2SetReal"):
                    h.set(v.name, float(np.nextafter(b, outward)))
                text = h.messages[-1][2]
                assert v.name in text and ("outside the valid range" in text or "outside the allowed range" in text
                                           or "must be" in text), text
                h.s.reset()
                h.initialization_mode()
    finally:
        h.close()


def test_every_real_has_a_unit_and_the_speed_shows_in_km_per_h(export):
    md = read_model_description(export("manchester-coach"))
    units = {u.name: u for u in md.unitDefinitions}
    for v in md.modelVariables:
        if v.type == "Real":
            assert v.unit in units, f"{v.name}: unit {v.unit!r}"
    speed = next(v for v in md.modelVariables if v.name == "V")
    assert speed.displayUnit == "km/h"
    kmh = next(d for d in units["m/s"].displayUnits if d.name == "km/h")
    assert float(kmh.factor) == 3.6
    # Coordinates carry a nominal.
    y = next(v for v in md.modelVariables if v.name == "wheelset[1].y")
    assert float(y.nominal) > 0


def test_metadata_attributes_are_filled(export):
    md = read_model_description(export("manchester-coach"))
    assert md.author == "railfmu"
    assert md.license == "Apache-2.0"
    assert md.version and re.fullmatch(r"\d+\.\d+\.\d+", md.version)


def test_the_icon_is_a_png_at_the_archive_root(export):
    with zipfile.ZipFile(export("manchester-coach")) as z:
        icon = z.read("model.png")
    # PNG signature, then the IHDR chunk with the width and height.
    assert icon[:8] == b"\x89PNG\r\n\x1a\n" and icon[12:16] == b"IHDR"
    width, height = int.from_bytes(icon[16:20], "big"), int.from_bytes(icon[20:24], "big")
    assert (width, height) == (128, 128)


def test_the_documentation_stands_alone(export):
    """No reference to files outside the FMU and no float noise (a number
    with 10 or more decimals) in the page or the vehicle file."""
    with zipfile.ZipFile(export("manchester-coach")) as z:
        names = set(z.namelist())
        for item in ["documentation/index.html", "resources/vehicle.toml"]:
            text = z.read(item).decode()
            for bad in ["../", "THEORY", "DESIGN.md", "FMI-NOTES", "data/"]:
                assert bad not in text, f"{item} cites {bad}"
            noise = re.findall(r"\d\.\d{10,}", text)
            assert not noise, f"{item}: {noise[:5]}"
            for ref in re.findall(r'(?:href|src)="([^"#:]+)"', text):
                assert f"documentation/{ref}" in names, f"{item} links {ref}, not in the FMU"
