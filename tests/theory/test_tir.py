"""The .tir reader (tyremjc.theory.tir) on two public files, units, and every error path.

The public files are in tests/data/tir/ (see its README.md: sources, commits, licences):
``externdata_sample.tir`` (MF 6.1, FITTYP 61, 205/60R15 dimensions) and
``chrono_mf_185_80R14.tir`` (MF 5.2, PAC2002, 185/80R14). The expected values below are
transcribed by hand from the files' text, not read back with the code under test.
"""

from __future__ import annotations

import dataclasses
import os
import pathlib

import hypothesis
import hypothesis.strategies as st
import pytest

from tyremjc.theory import tir as tr

DATA = pathlib.Path(__file__).resolve().parents[1] / "data" / "tir"
MF61 = DATA / "externdata_sample.tir"
MF52 = DATA / "chrono_mf_185_80R14.tir"

# A synthetic MF 6.2 file in millimetres, kilonewtons and bar (values of the order of a
# 205/60R15 MF-Swift file; written for this test).
SYNTHETIC_62 = """\
[MDI_HEADER]
FILE_TYPE = 'tir'
$ a dollar comment line
! a bang comment line
[UNITS]
LENGTH = 'mm'          $ millimetres
FORCE = 'kN'
ANGLE = 'radians'
MASS = 'kg'
TIME = 'second'
PRESSURE = 'bar'
[MODEL]
FITTYP = 62
PROPERTY_FILE_FORMAT = 'MF62'  ! an inline bang comment
LONGVL = 16700.0
[DIMENSION]
UNLOADED_RADIUS = 313.5
WIDTH = 205
ASPECT_RATIO = 0.60
RIM_RADIUS = 190.5
[OPERATING_CONDITIONS]
NOMPRES = 2.2
INFLPRES = 2.0
[INERTIA]
BELT_MASS = 7.698
BELT_IYY = 488900.0
[VERTICAL]
FNOMIN = 4.0
VERTICAL_STIFFNESS = 0.2096515
[STRUCTURAL]
LONGITUDINAL_STIFFNESS = 0.3819134
LATERAL_STIFFNESS = 0.1576325
YAW_STIFFNESS = 5000.0
FREQ_LONG = 76.63
FREQ_LAT = 41.47
FREQ_YAW = 53.46
FREQ_WINDUP = 67.73
[LONGITUDINAL_COEFFICIENTS]
PKX1 = 2.1687D+01
"""


def test_mf61_public_file_values_and_sections():
    t = tr.read_tir(MF61)
    assert t.mf_version == "6.1"
    assert t.unloaded_radius_m == 0.3135 and t.width_m == 0.205 and t.aspect_ratio == 0.60
    assert t.rim_radius_m == 0.1905 and t.fnomin_n == 4000.0 and t.longvl_mps == 16.7
    assert t.nompres_pa == 200000.0 and t.inflpres_pa == 200000.0
    assert t.vertical_stiffness_n_per_m == 209651.0
    assert t.belt_mass_kg == 7.247  # [INERTIA] BELT_MASS (MBELT 7.247 too)
    assert t.value("MODEL", "TYRESIDE") == "Left"  # a quoted string, comment stripped
    assert t.value("INERTIA", "GRAVITY") == -9.81
    assert t.number("LONGITUDINAL_COEFFICIENTS", "PHX1") == 2.1615e-04
    c = t.coefficients()
    assert c["PKY1"] == -15.324 and c["QSY8"] == -0.4089 and c["LFZO"] == 1.0
    assert "FNOMIN" not in c  # [VERTICAL] is not a coefficient section
    assert len(t.sections) == 19  # every [SECTION] of the file, as read
    # No [STRUCTURAL] in this file: a clear message naming the section and the key.
    with pytest.raises(tr.TirKeyError, match=r"\[STRUCTURAL\] FREQ_LAT.*no \[STRUCTURAL\]"):
        _ = t.freq_lat_hz
    # optional(): the accessor's value, or None where the file lacks it.
    assert t.optional("freq_lat_hz") is None
    assert t.optional("fnomin_n") == t.fnomin_n


def test_mf52_public_file_values_tables_and_missing_pressure():
    t = tr.read_tir(MF52)
    assert t.mf_version == "5.2"  # PROPERTY_FILE_FORMAT = 'PAC2002', no FITTYP
    assert t.unloaded_radius_m == 0.376 and t.width_m == 0.185 and t.aspect_ratio == 0.8
    assert t.rim_radius_m == 0.1778 and t.fnomin_n == 3800.0 and t.longvl_mps == 16.7
    assert t.vertical_stiffness_n_per_m == 1.75e5
    assert t.belt_mass_kg == 3.5  # [ALIGNING_COEFFICIENTS] MBELT
    assert t.tables["SHAPE"] == ((1.0, 0.0), (1.0, 0.4), (1.0, 0.9), (0.9, 1.0))
    assert t.value("MODEL", "TYRESIDE") == "LEFT"
    assert t.number("ALIGNING_COEFFICIENTS", "QDZ6") == -0.0073867
    with pytest.raises(tr.TirKeyError) as err:
        _ = t.nompres_pa
    assert "[OPERATING_CONDITIONS] NOMPRES or [TIRE_CONDITIONS] IP_NOM" in str(err.value)
    with pytest.raises(tr.TirKeyError, match=r"\[STRUCTURAL\] LONGITUDINAL_STIFFNESS"):
        _ = t.longitudinal_stiffness_n_per_m


def test_units_convert_to_si():
    t = tr.parse_tir(SYNTHETIC_62)
    assert t.mf_version == "6.2"
    assert t.unloaded_radius_m == pytest.approx(0.3135, rel=1e-15)
    assert t.width_m == pytest.approx(0.205) and t.rim_radius_m == pytest.approx(0.1905)
    assert t.longvl_mps == pytest.approx(16.7)  # mm/s -> m/s
    assert t.fnomin_n == pytest.approx(4000.0)  # kN -> N
    assert t.nompres_pa == pytest.approx(2.2e5) and t.inflpres_pa == pytest.approx(2.0e5)
    assert t.vertical_stiffness_n_per_m == pytest.approx(209651.5)  # kN/mm -> N/m
    assert t.longitudinal_stiffness_n_per_m == pytest.approx(381913.4)
    assert t.lateral_stiffness_n_per_m == pytest.approx(157632.5)
    assert t.yaw_stiffness_nm_per_rad == pytest.approx(5000.0e3 * 1e-3)  # kN mm -> N m
    assert (t.freq_long_hz, t.freq_lat_hz, t.freq_yaw_hz, t.freq_windup_hz) == (
        76.63, 41.47, 53.46, 67.73)  # fmt: skip
    assert t.belt_mass_kg == 7.698
    assert t.si("INERTIA", "BELT_IYY") == pytest.approx(0.4889)  # kg mm^2 -> kg m^2
    assert t.number("LONGITUDINAL_COEFFICIENTS", "PKX1") == 21.687  # Fortran D exponent
    with pytest.raises(ValueError, match="no known unit"):
        t.si("LONGITUDINAL_COEFFICIENTS", "PKX1")


def test_pressure_without_a_pressure_unit_is_force_per_length_squared():
    t = tr.parse_tir("[UNITS]\nLENGTH='mm'\nFORCE='newton'\n[OPERATING_CONDITIONS]\nNOMPRES=0.22\n")
    assert t.nompres_pa == pytest.approx(2.2e5)  # N/mm^2 = 1e6 Pa
    t = tr.parse_tir("[OPERATING_CONDITIONS]\nNOMPRES=220000\n")  # no [UNITS]: SI
    assert t.nompres_pa == 220000.0


def test_result_is_read_only():
    t = tr.read_tir(MF61)
    with pytest.raises(TypeError):
        t.sections["DIMENSION"]["WIDTH"] = 1.0  # type: ignore[index]
    with pytest.raises(dataclasses.FrozenInstanceError):
        t.source = "x"  # type: ignore[misc]


@pytest.mark.parametrize(
    ("text", "line", "words"),
    [
        ("[UNITS\n", 1, "bad section header"),
        ("$c\nWIDTH = 1\n", 2, "before any [SECTION]"),
        ("[A]\nK = abc\n", 2, "not a number or a quoted string"),
        ("[A]\nK = 'open\n", 2, "unterminated string"),
        ("[A]\nK =\n", 2, "has no value"),
        ("[A]\nK = 1\n\nK = 2\n", 4, "again (first on line 2)"),
        ("[A]\n1K = 2\n", 2, "bad key"),
        ("[A]\nfoo bar\n", 2, "neither KEY = value nor a row of numbers"),
        ("[A]\nK = 1e999\n", 2, "not finite"),
        ("[UNITS]\nLENGTH = 'furlong'\n", 2, "not a known unit"),
        ("[A]\n" + "K" * 5000 + "\n", 2, "over 4096 characters"),
    ],
)
def test_bad_files_give_one_line_errors_with_the_line(text, line, words):
    with pytest.raises(tr.TirFormatError) as err:
        tr.parse_tir(text, source="f.tir")
    message = str(err.value)
    assert message.startswith(f"f.tir:{line}: ") and words in message and "\n" not in message


def test_unknown_or_absent_version():
    with pytest.raises(tr.TirFormatError, match=r"f.tir:2: \[MODEL\] FITTYP = 99.0"):
        _ = tr.parse_tir("[MODEL]\nFITTYP = 99\n", source="f.tir").mf_version
    with pytest.raises(tr.TirKeyError, match="cannot tell the Magic Formula version"):
        _ = tr.parse_tir("[MODEL]\nPROPERTY_FILE_FORMAT = 'XYZ'\n").mf_version
    assert tr.parse_tir("[MODEL]\nFITTYP = 6\n").mf_version == "5.2"
    assert tr.parse_tir("[MODEL]\nPROPERTY_FILE_FORMAT = 'mf61'\n").mf_version == "6.1"


def test_reading_is_bounded(tmp_path):
    if os.path.exists("/dev/zero"):
        with pytest.raises(tr.TirFormatError, match="not a regular file"):
            tr.read_tir("/dev/zero")
    with pytest.raises(tr.TirFormatError, match="not a regular file"):
        tr.read_tir(tmp_path)
    big = tmp_path / "big.tir"
    big.write_bytes(b"$" * (tr.MAX_BYTES + 1))
    with pytest.raises(tr.TirFormatError, match="over the 1000000-byte limit"):
        tr.read_tir(big)
    binary = tmp_path / "bin.tir"
    binary.write_bytes(b"[A]\nK = 1\x00\n")
    with pytest.raises(tr.TirFormatError, match="binary data"):
        tr.read_tir(binary)
    latin = tmp_path / "latin.tir"
    latin.write_bytes("! Reifen f\u00fcr Tests\n[A]\nK = 1\n".encode("latin-1"))
    assert tr.read_tir(latin).number("A", "K") == 1.0
    with pytest.raises(FileNotFoundError):
        tr.read_tir(tmp_path / "absent.tir")


@hypothesis.settings(derandomize=True, max_examples=300, deadline=None)
@hypothesis.given(st.text(alphabet=st.sampled_from("[]=$!'\"AK_ 019.-+eD{}\n\t"), max_size=200))
def test_any_text_reads_or_raises_the_format_error(text):
    try:
        t = tr.parse_tir(text)
    except tr.TirFormatError as exc:
        assert "\n" not in str(exc)
        return
    for section, values in t.sections.items():
        for key in values:
            assert t.has(section, key)
