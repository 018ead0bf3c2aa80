"""The Magic Formula (tyremjc.theory.magic_formula) against values evaluated by hand.

Every expected number is written out from the file's coefficients (transcribed from
tests/data/tir/*.tir by hand) and the published equations, with plain ``math``; curves are
checked against a second formulation: the finite-difference slope of Fy0 and Fx0 at zero
slip against the stiffnesses, the slope in camber against Kyg0, the peak of Fx0 against Dx.
"""

from __future__ import annotations

import math
import pathlib

import numpy as np
import pytest

from tyremjc.theory import magic_formula as mfm
from tyremjc.theory import tir as tr

DATA = pathlib.Path(__file__).resolve().parents[1] / "data" / "tir"


@pytest.fixture(scope="module")
def mf61() -> mfm.MagicFormula:
    return mfm.MagicFormula.from_tir(tr.read_tir(DATA / "externdata_sample.tir"))


@pytest.fixture(scope="module")
def mf52() -> mfm.MagicFormula:
    return mfm.MagicFormula.from_tir(tr.read_tir(DATA / "chrono_mf_185_80R14.tir"))


@pytest.fixture(scope="module")
def mf62(tmp_path_factory) -> mfm.MagicFormula:
    """The MF 6.1 file made a 6.2 MF-Swift file: FITTYP 62 and a [STRUCTURAL] section."""
    text = (DATA / "externdata_sample.tir").read_text()
    assert "FITTYP                   = 61" in text
    text = text.replace("FITTYP                   = 61", "FITTYP                   = 62")
    text += "[STRUCTURAL]\nLONGITUDINAL_STIFFNESS = 381913.4\nLATERAL_STIFFNESS = 157632.5\n"
    text += "PCFX1 = 0.18677\nPCFY1 = 0.16365\nPCFY3 = 0.24993\n"
    return mfm.MagicFormula.from_tir(tr.parse_tir(text, source="mf62"))


# ----------------------------------------------------------------- MF 6.1 by hand
# externdata_sample.tir: FNOMIN 4000, LFZO 1, R0 0.3135, NOMPRES 2e5, LONGVL 16.7, all L* = 1.
FZ0, R0 = 4000.0, 0.3135
KXK_61 = FZ0 * 21.687  # 4.E15 at dfz = 0, dpi = 0: Fz PKX1 exp(0) = 86748 N
KYA_61 = -15.324 * FZ0 * math.sin(2.0005 * math.atan(1.0 / 1.715))  # 4.E25: PKY1 Fz0 sin(..)
KYG_61 = FZ0 * -0.8987  # 4.E30: Fz PKY6
MY_61 = -R0 * FZ0 * (0.00702 + 0.001515 + 8.514e-5)  # A48 at Vx = V0: QSY1 + QSY3 + QSY4


def _trail_61_at_zero() -> float:
    """4.E33 at alpha = 0: t = Dt cos(Ct arctan(Bt at - Et (Bt at - arctan(Bt at))))."""
    bt, ct, at = 12.035, 1.2923, 0.0014333  # QBZ1, QCZ1, alpha_t = SHt = QHZ1
    dt = FZ0 * (R0 / FZ0) * 0.09068  # 4.E42: Fz (R0/Fz0') QDZ1
    et = -1.7924 * (1 + 0.2895 * (2 / math.pi) * math.atan(bt * ct * at))  # 4.E44
    return dt * math.cos(ct * math.atan(bt * at - et * (bt * at - math.atan(bt * at))))


def _mzr_61_at_zero() -> float:
    """4.E36-4.E38, 4.E45, 4.E47 at alpha = 0: Dr cos(arctan(Br alpha_r))."""
    shy = -0.001806  # PHY1
    svy = FZ0 * -0.00661 * 1.0  # Fz PVY1 LMUY' (4.E8: LMUY' = 10*1/(1+9*1) = 1)
    alpha_r = shy + svy / KYA_61
    br = 34.5  # QBZ9 (QBZ10 = 0)
    dr = FZ0 * R0 * 0.0017015  # Fz R0 QDZ6
    return dr * math.cos(math.atan(br * alpha_r))


def test_mf61_steady_state_by_hand(mf61):
    s = mfm.steady_state(mf61)
    assert s.version == "6.1" and s.fz_n == FZ0 and s.pressure_pa == 2e5
    assert s.kxk_n == pytest.approx(KXK_61, rel=1e-12)
    assert s.kya_n_per_rad == pytest.approx(KYA_61, rel=1e-12)
    assert s.kya_n_per_rad == pytest.approx(-53355, rel=1e-4)  # = -931.2 N/deg
    assert s.kyg0_n_per_rad == pytest.approx(KYG_61, rel=1e-12)
    assert s.trail_m == pytest.approx(_trail_61_at_zero(), rel=1e-9)
    assert s.mzr_nm == pytest.approx(_mzr_61_at_zero(), rel=1e-6)
    assert s.my_nm == pytest.approx(MY_61, rel=1e-12)
    assert s.rolling_resistance_n == pytest.approx(-MY_61 / R0, rel=1e-12)  # 34.48 N
    assert s.mu_x == pytest.approx(1.0422, rel=1e-12)  # PDX1
    assert s.mu_y == pytest.approx(0.8785, rel=1e-12)  # |PDY1|
    # No [STRUCTURAL] (sigma = K / c): the file's PTX/PTY coefficients, by hand at FNOMIN
    # (dfz = 0, LFZO = LSGKP = LSGAL = 1): sigma_kappa = Fz0 PTX1 R0 / Fz0 = PTX1 R0,
    # sigma_alpha = PTY1 sin(2 atan(1 / PTY2)) R0.
    assert s.sigma_kappa_m == pytest.approx(1.98 * R0, rel=1e-12)  # 0.6207 m
    assert s.sigma_alpha_m == pytest.approx(1.8 * math.sin(2 * math.atan(1 / 1.8)) * R0, rel=1e-12)
    assert "no [STRUCTURAL]" in s.relaxation_method


def test_mf61_off_nominal_load_and_pressure_by_hand(mf61):
    fz, p = 6000.0, 2.2e5
    dfz, dpi = (fz - FZ0) / FZ0, (p - 2e5) / 2e5  # 0.5, 0.1
    kxk = fz * (21.687 + 13.728 * dfz) * math.exp(-0.4098 * dfz)  # 4.E15 with PKX2, PKX3
    kxk *= 1 + -0.3485 * dpi + 0.37824 * dpi**2  # PPX1, PPX2
    assert mf61.fx0_factors(fz=fz, p=p)["K"] == pytest.approx(kxk, rel=1e-12)
    arg = fz / (1.715 * (1 + -0.06523 * dpi) * FZ0)  # PKY2 (1 + PPY2 dpi) Fz0'
    kya = -15.324 * FZ0 * (1 + -0.6255 * dpi) * math.sin(2.0005 * math.atan(arg))  # PPY1
    assert mf61.fy0_factors(fz=fz, p=p)["K"] == pytest.approx(kya, rel=1e-12)
    mux = (1.0422 + -0.08285 * dfz) * (1 + -0.09603 * dpi + 0.06518 * dpi**2)  # 4.E13
    assert mf61.fx0_factors(fz=fz, p=p)["mu"] == pytest.approx(mux, rel=1e-12)
    muy = (0.8785 + -0.06452 * dfz) * (1 + -0.16666 * dpi + -0.2811 * dpi**2)  # 4.E23
    assert mf61.fy0_factors(fz=fz, p=p)["mu"] == pytest.approx(muy, rel=1e-12)
    kyg = fz * (-0.8987 + -0.23303 * dfz)  # 4.E30 (PPY5 = 0)
    assert mf61.fy0_factors(fz=fz, p=p)["Kyg0"] == pytest.approx(kyg, rel=1e-12)
    dt = fz * (R0 / FZ0) * (0.09068 + -0.00565 * dfz) * (1 - -0.4408 * dpi)  # 4.E42, PPZ1
    assert mf61.trail_factors(fz=fz, p=p)["D"] == pytest.approx(dt, rel=1e-12)
    # A48: My = -R0 Fz0 (QSY1 + QSY3 + QSY4) (Fz/Fz0)^QSY7 (p/p0)^QSY8
    my = -R0 * FZ0 * (0.00702 + 0.001515 + 8.514e-5) * 1.5**0.9008 * 1.1**-0.4089
    assert mf61.my(fz=fz, p=p) == pytest.approx(my, rel=1e-12)


def test_mf62_relaxation_lengths_are_slip_stiffness_over_carcass_stiffness(mf62):
    s = mfm.steady_state(mf62)
    assert s.version == "6.2"
    # Besselink et al. (2010) eq. 19 at FNOMIN, NOMPRES (the PCF* factors are 1 there).
    assert s.sigma_kappa_m == pytest.approx(KXK_61 / 381913.4, rel=1e-12)  # 0.2271 m
    assert s.sigma_alpha_m == pytest.approx(-KYA_61 / 157632.5, rel=1e-12)  # 0.3385 m
    sx, sy, _ = mf62.relaxation_lengths(fz=6000.0, p=2.2e5)
    cx = 381913.4 * (1 + 0.18677 * 0.5)  # eq. 17 (PCFX2 = PCFX3 = 0)
    cy = 157632.5 * (1 + 0.16365 * 0.5) * (1 + 0.24993 * 0.1)  # eq. 18
    assert sx == pytest.approx(mf62.fx0_factors(fz=6000.0, p=2.2e5)["K"] / cx, rel=1e-12)
    assert sy == pytest.approx(-mf62.fy0_factors(fz=6000.0, p=2.2e5)["K"] / cy, rel=1e-12)


# ----------------------------------------------------------------- MF 5.2 by hand
# chrono_mf_185_80R14.tir: FNOMIN 3800, LFZO 1, R0 0.376, LONGVL 16.7, all L* = 1.
FZ52, R52 = 3800.0, 0.376
KYA_52 = -12.536 * FZ52 * math.sin(2 * math.atan(1 / 1.3856))  # PKY1 Fz0 sin(2 atan(1/PKY2))


def test_mf52_steady_state_by_hand(mf52):
    s = mfm.steady_state(mf52)
    assert s.version == "5.2" and s.pressure_pa is None
    assert s.kxk_n == pytest.approx(FZ52 * 19.733, rel=1e-12)  # Fz PKX1
    assert s.kya_n_per_rad == pytest.approx(KYA_52, rel=1e-12)
    # 5.2 camber stiffness: dFy/dgamma = PHY3 Kya + Fz (PVY3 + PVY4 dfz), dfz = 0
    assert s.kyg0_n_per_rad == pytest.approx(0.037561 * KYA_52 + FZ52 * -0.38166, rel=1e-12)
    assert s.sigma_kappa_m == pytest.approx(1.9021 * R52, rel=1e-12)  # PTX1 R0 at Fz0
    assert s.sigma_alpha_m == pytest.approx(
        1.8473 * math.sin(2 * math.atan(1 / 1.9465)) * R52, rel=1e-12
    )  # PTY1 sin(2 atan(Fz/(PTY2 Fz0))) R0
    assert s.my_nm == pytest.approx(-R52 * FZ52 * 0.01, rel=1e-12)  # QSY1 only
    assert s.rolling_resistance_n == pytest.approx(38.0, rel=1e-12)
    assert s.mu_x == pytest.approx(1.09, rel=1e-12) and s.mu_y == pytest.approx(0.94002)
    bt, ct, at = 9.2824, 1.1119, 0.0019422  # QBZ1, QCZ1, SHt = QHZ1
    et = -2.9203 * (1 + 0.32935 * (2 / math.pi) * math.atan(bt * ct * at))
    t = R52 * 0.14332 * math.cos(ct * math.atan(bt * at - et * (bt * at - math.atan(bt * at))))
    assert s.trail_m == pytest.approx(t, rel=1e-9)


# ----------------------------------------------------------------- second formulations
def _central(f, x0: float, h: float) -> float:
    return float((f(x0 + h) - f(x0 - h)) / (2 * h))


@pytest.mark.parametrize("name", ["mf61", "mf52"])
@pytest.mark.parametrize("fz", [4000.0, 2500.0])
def test_slopes_at_zero_slip_equal_the_stiffnesses(name, fz, request):
    mf = request.getfixturevalue(name)
    fx, fy = mf.fx0_factors(fz=fz), mf.fy0_factors(fz=fz)
    # dFx0/dkappa at kappa_x = 0 (kappa = -SHx) is Kxk; measured rel. error <= 1.4e-10.
    kxk = _central(lambda k: mf.fx0(k, fz=fz), -fx["SH"], 1e-6)
    assert kxk == pytest.approx(fx["K"], rel=5e-10)
    # dFy0/dalpha at alpha_y = 0 (tan(alpha) = -SHy) is Kya (1 + SHy^2); measured <= 7.5e-11.
    a0 = -math.atan(fy["SH"])
    kya = _central(lambda a: mf.fy0(a, fz=fz), a0, 1e-6)
    assert kya == pytest.approx(fy["K"] * (1 + fy["SH"] ** 2), rel=5e-10)
    # dFy0/dgamma at alpha_y = 0 is the camber stiffness Kyg0; measured rel. error <= 5.6e-7
    # (the |gamma| terms, PKY3 and QBZ5, make the central difference O(h)).
    kyg = _central(lambda g: mf.fy0(a0, gamma=g, fz=fz), 0.0, 1e-6)
    assert kyg == pytest.approx(fy["Kyg0"], rel=2e-6)


@pytest.mark.parametrize("name", ["mf61", "mf52"])
def test_peak_of_fx0_is_dx_plus_svx(name, request):
    mf = request.getfixturevalue(name)
    f = mf.fx0_factors()
    kappa = np.linspace(0.0, 1.0, 200001)  # the driving peak (Cx > 1: sin reaches 1)
    peak = float(np.max(mf.fx0(kappa)))
    assert f["C"] > 1.0
    assert peak == pytest.approx(f["D"] + f["SV"], rel=1e-7)  # grid error ~1e-9
    # Over kappa in [-1, 1] the larger |Fx0| peak is the one SVx adds to: D + |SVx|.
    ratio = mfm.steady_state(mf).peak_fx_ratio
    assert ratio * mf.fz0 == pytest.approx(f["D"] + abs(f["SV"]), rel=1e-7)


def test_mz0_is_odd_around_the_trail_when_shifts_vanish():
    # A file with no shifts, no camber terms and no E asymmetry: Mz0 is odd in alpha, and
    # no residual moment (QDZ6 = 0): small-slip Mz0 = -Dt Kya alpha (4.E48, K_za0 = Dt0 Kya0).
    text = """[MODEL]\nFITTYP = 61\nLONGVL = 16.7\n[DIMENSION]\nUNLOADED_RADIUS = 0.3\n
[VERTICAL]\nFNOMIN = 4000\n[LATERAL_COEFFICIENTS]\nPCY1 = 1.3\nPDY1 = 0.9\nPEY1 = -0.8
PKY1 = -15\nPKY2 = 1.7\nPKY4 = 2\n[ALIGNING_COEFFICIENTS]\nQBZ1 = 12\nQCZ1 = 1.3\nQDZ1 = 0.09
QEZ1 = -1.5\n"""
    mf = mfm.MagicFormula.from_tir(tr.parse_tir(text))
    alpha = np.array([1e-4, 0.02, 0.1])
    mz, t, mzr = mf.mz0(alpha)
    mz_neg, _, _ = mf.mz0(-alpha)
    assert np.allclose(mz, -mz_neg, rtol=1e-12) and np.all(mzr == 0.0)
    kya = -15 * 4000 * math.sin(2 * math.atan(1 / 1.7))
    dt = 4000 * (0.3 / 4000) * 0.09
    # Small slip: -Dt Kya tan(alpha) cos(alpha); measured rel. error 1.7e-6 at 1e-4 rad.
    assert mz[0] == pytest.approx(-dt * kya * math.sin(1e-4), rel=5e-6)
    assert t[0] == pytest.approx(dt, rel=3e-6)  # measured 1.2e-6: cos(Ct Bt alpha) ~ 1


def test_missing_inputs_are_named(mf52):
    t = tr.parse_tir(
        "[MODEL]\nFITTYP = 61\n[DIMENSION]\nUNLOADED_RADIUS=0.3\n[VERTICAL]\nFNOMIN=4000\n"
    )
    mf = mfm.MagicFormula.from_tir(t)
    with pytest.raises(tr.TirKeyError, match="Fx0 needs PCX1, PDX1, PKX1"):
        mf.fx0(0.1)
    t = tr.parse_tir(
        "[MODEL]\nFITTYP = 61\n[DIMENSION]\nUNLOADED_RADIUS=0.3\n[VERTICAL]\nFNOMIN=4000\n"
        "[LONGITUDINAL_COEFFICIENTS]\nPCX1 = 1.6\nPDX1 = 1.0\nPKX1 = 20\n"
    )
    with pytest.raises(tr.TirKeyError, match="a pressure needs .*NOMPRES"):
        mfm.MagicFormula.from_tir(t).fx0(0.1, p=2e5)
    with pytest.raises(ValueError, match="fz must be a positive load"):
        mf52.fx0(0.1, fz=-1.0)
    with pytest.raises(tr.TirKeyError, match="UNLOADED_RADIUS"):
        mfm.MagicFormula.from_tir(tr.parse_tir("[MODEL]\nFITTYP = 61\n"))
    deg = tr.parse_tir("[UNITS]\nANGLE='degree'\n[MODEL]\nFITTYP=61\n")
    with pytest.raises(ValueError, match="ANGLE must be radians"):
        mfm.MagicFormula.from_tir(deg)
