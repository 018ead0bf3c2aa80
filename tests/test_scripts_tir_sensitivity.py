"""scripts/tir_sensitivity.py: the tables of docs/calibration.md, section 3 (the cheap parts).

On the tests' synthetic MF 6.2 file (the MF-Swift 205/60R15's [STRUCTURAL] values) with a
RIM_WIDTH, calibrated by the quick calibration: the section's arc checked by inverting
the arc-length relation, the FREQ_LONG row checked against the ring it was solved on.
"""

from __future__ import annotations

import math

import pytest
import scipy.optimize

from tests.theory.test_tir import SYNTHETIC_62
from tyremjc.sim import tir_calibration
from tyremjc.sim import tir_compare
from tyremjc.theory.tir import parse_tir


def test_the_string_rows(load_script):
    script = load_script("tir_sensitivity")
    text = SYNTHETIC_62.replace("RIM_RADIUS = 190.5\n", "RIM_RADIUS = 190.5\nRIM_WIDTH = 152\n")
    tir = parse_tir(text, source="synthetic MF 6.2 with RIM_WIDTH")
    tyre = tir_calibration.calibrate_from_tir(tir).tyre
    # The section's arc: the circular arc of that length over the chord L0 (the radius
    # found from the arc length by a root) bulges by (WIDTH - RIM_WIDTH) / 2 = 26.5 mm.
    ls = script.section_string_length(tyre, tir)
    chord = tyre.sidewall_geometry().deflated_distance
    radius = scipy.optimize.brentq(
        lambda r: 2 * r * math.asin(chord / (2 * r)) - ls, 0.5 * chord * (1 + 1e-12), 10.0,
        xtol=1e-15,
    )  # fmt: skip
    assert radius - math.sqrt(radius**2 - chord**2 / 4) == pytest.approx(0.0265, rel=1e-9)
    rows = script.strings(tyre, tir, m=64, soft_tread=1e7)
    assert rows[0]["string_length_m"] == tyre.sidewall.string_length
    met = next(r for r in rows if r["what"] == "FREQ_LONG met on the ring")
    assert met["freq_long_ring_hz"] == pytest.approx(76.63, rel=1e-9)
    again = script._with_string(tyre, met["string_length_m"])
    assert tir_compare.freq_long_hz(again) == pytest.approx(76.63, rel=1e-9)
    # The string sidewall: a shorter string is stiffer (k_r) and so is the belt's translation.
    table = sorted(rows, key=lambda r: r["string_length_m"])
    for key in ("radial_stiffness_n_per_m2", "freq_long_ring_hz"):
        values = [r[key] for r in table]
        assert values == sorted(values, reverse=True), key
    section = rows[-1]
    assert section["what"] == "the section's arc" and section["string_length_m"] == ls
    # Measured (TNO's file, the same values): 377.2 and 346.8 kN/m; a softer radial tread
    # lowers the loaded plate, and both stay above the file's VERTICAL_STIFFNESS.
    k_z, soft = section["vertical_plate_n_per_m"], section["vertical_plate_soft_tread_n_per_m"]
    assert tir.vertical_stiffness_n_per_m < soft < k_z


def test_the_files_deflection_at_fnomin(load_script):
    """MF 6.x's vertical law solved at FNOMIN: the law at the descent gives FNOMIN back and
    its slope there (central differences) VERTICAL_STIFFNESS, on ExternData's MF 6.1 file
    (QFZ2 = 15.4); without the quadratic term the descent is FNOMIN / C_z exactly."""
    from tests.theory.test_tir import MF61
    from tyremjc.theory.tir import read_tir

    script = load_script("tir_sensitivity")
    tir = read_tir(MF61)
    r0, fz0, c_z = tir.unloaded_radius_m, tir.fnomin_n, tir.vertical_stiffness_n_per_m
    q2 = 15.4
    q1 = math.sqrt((c_z * r0 / fz0) ** 2 - 4 * q2)

    def law(rho: float) -> float:
        return (q1 * rho / r0 + q2 * (rho / r0) ** 2) * fz0

    rho = script.file_deflection_m(tir)
    assert law(rho) == pytest.approx(fz0, rel=1e-12)
    h = 1e-6
    assert (law(rho + h) - law(rho - h)) / (2 * h) == pytest.approx(c_z, rel=1e-8)
    # The quadratic term makes the law progressive: the descent exceeds FNOMIN / C_z.
    assert rho > fz0 / c_z
    linear = parse_tir(SYNTHETIC_62)  # no [VERTICAL] Q_FZ2
    assert script.file_deflection_m(linear) == pytest.approx(
        linear.fnomin_n / linear.vertical_stiffness_n_per_m, rel=1e-14
    )
