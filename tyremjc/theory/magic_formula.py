"""The Magic Formula's steady-state pure-slip forces and moments, MF 5.2, 6.1 and 6.2.

Implemented from the published equations (not from any code):

* MF 6.1 / 6.2: Pacejka, *Tire and Vehicle Dynamics*, 3rd ed. (2012), section 4.3.2,
  eqs. (4.E1)-(4.E49) (pure slip), with the inflation-pressure terms (PPX*, PPY*, PPZ*) of
  Besselink, Schmeitz & Pacejka, "An improved Magic Formula/Swift tyre model that can handle
  inflation pressure changes", *Vehicle System Dynamics* 48 sup1 (2010) 337-352. Where the two
  differ the paper's appendix is used, as the 6.1/6.2 property files carry its coefficients:
  the trail stiffness factor Bt (A58: QBZ4 gamma + QBZ5 |gamma|; the book's 4.E40 has a QBZ6
  that no file has), the peak trail Dt (A60: QDZ3 gamma), and the rolling resistance moment
  My (A48; the book's 4.E70 has Fz where the paper has Fz0 in front). The overall carcass
  stiffnesses and the relaxation lengths are the paper's eqs. (17)-(19):
  c_x = LONGITUDINAL_STIFFNESS (1 + PCFX1 dfz + PCFX2 dfz^2)(1 + PCFX3 dpi), likewise c_y,
  sigma_kappa = Kxk / c_x, sigma_alpha = Kya / c_y.
* MF 5.2 (PAC2002): the same book section with the 5.2 forms of the 2nd edition (Pacejka 2006,
  section 4.3.2, and the MF-Tyre 5.2 / ADAMS PAC2002 equation set): no pressure terms; the
  cornering stiffness Kya = PKY1 Fz0' sin(2 arctan(Fz / (PKY2 Fz0'))) (1 - PKY3 |gamma_y|)
  (the 6.1 form with PKY4 = 2, PKY5 = 0); camber through the shifts SHy = ... + PHY3 gamma_y,
  SVy = Fz (... + (PVY3 + PVY4 dfz) gamma_y) LMUY (so the camber stiffness at zero slip is
  Kyg0 = (PHY3 Kya + Fz (PVY3 + PVY4 dfz) LMUY) LGAY, not 6.1's 4.E30); gamma_x, gamma_y,
  gamma_z = gamma LGAX, LGAY, LGAZ; SVx and SVy scaled by LMUX, LMUY (not 4.E8's primed
  factors); Mz0 = -t Fy0 + Mzr with the cambered Fy0; My = -R0 Fz (QSY1 + QSY2 Fx/Fz0 +
  QSY3 |Vx/V0| + QSY4 (Vx/V0)^4) LMY; relaxation lengths from PTX1-3 and PTY1-2:
  sigma_kappa = Fz (PTX1 + PTX2 dfz) exp(-PTX3 dfz) (R0/Fz0) LSGKP,
  sigma_alpha = PTY1 sin(2 arctan(Fz / (PTY2 Fz0'))) (1 - PKY3 |gamma|) R0 LFZO LSGAL.

Conventions: the file's own axis system (TYDEX/ISO W: a positive slip angle gives a negative
side force when PKY1 < 0), slip kappa [-], angles alpha and gamma [rad], forces [N],
moments [N m], free rolling forward (Vcx > 0), no turn slip (all zeta = 1), LMUV = 0.
Coefficients missing from a file take the MF defaults: 0 for P/Q/R/S coefficients, 1 for
scaling factors L*; the coefficients each quantity cannot do without are required.
"""

from __future__ import annotations

import dataclasses
import math
import types
from collections.abc import Mapping

import numpy as np

from tyremjc.theory.tir import TirFile
from tyremjc.theory.tir import TirKeyError

__all__ = ["MagicFormula", "SteadyState", "steady_state"]

_EPS = 1e-9  # the eps of 4.E16, 4.E26, 4.E39: keeps divisions defined [-]
_A_MU = 10.0  # 4.E8's A_mu [-]


def _sgn(x: float) -> float:
    return 1.0 if x >= 0 else -1.0


def _mf(b: float, c: float, d: float, e: np.ndarray | float, x: np.ndarray) -> np.ndarray:
    """The Magic Formula sine form, D sin(C arctan(B x - E (B x - arctan(B x))))."""
    bx = b * x
    return d * np.sin(c * np.arctan(bx - e * (bx - np.arctan(bx))))


def _structural(tir: TirFile) -> dict[str, float]:
    """The dimensionless load and pressure factors of [STRUCTURAL] (Besselink eqs. 17-18)."""
    keys = ("PCFX1", "PCFX2", "PCFX3", "PCFY1", "PCFY2", "PCFY3")
    return {k: tir.number("STRUCTURAL", k) for k in keys if tir.has("STRUCTURAL", k)}


@dataclasses.dataclass(frozen=True, kw_only=True)
class MagicFormula:
    """A Magic Formula tyre from a property file: pure-slip Fx0, Fy0, Mz0 and My.

    Attributes:
        version: ``"5.2"``, ``"6.1"`` or ``"6.2"``.
        r0: UNLOADED_RADIUS [m].
        fz0: FNOMIN, the nominal load [N].
        p0: NOMPRES [Pa], or None (MF 5.2 files without one: no pressure dependence).
        v0: LONGVL, the measurement speed [m/s], or None.
        c_x: [STRUCTURAL] LONGITUDINAL_STIFFNESS [N/m], or None.
        c_y: [STRUCTURAL] LATERAL_STIFFNESS [N/m], or None.
        coefficients: The Magic Formula coefficients [-] (see :meth:`TirFile.coefficients`).
        source: The file read.
    """

    version: str
    r0: float
    fz0: float
    p0: float | None
    v0: float | None
    c_x: float | None
    c_y: float | None
    coefficients: Mapping[str, float]
    source: str

    @classmethod
    def from_tir(cls, tir: TirFile) -> MagicFormula:
        """The Magic Formula of a property file (its radius, load, pressure, coefficients).

        Raises:
            TirKeyError: The file lacks UNLOADED_RADIUS, FNOMIN or its MF version.
            ValueError: The file's ANGLE unit is not the radian (the coefficients assume it).
        """
        if not tir.angle_in_radians():
            raise ValueError(f"{tir.source}: [UNITS] ANGLE must be radians for the MF equations.")

        def optional(name: str) -> float | None:
            try:
                return tir.quantity(name)
            except TirKeyError:
                return None

        return cls(
            version=tir.mf_version,
            r0=tir.unloaded_radius_m,
            fz0=tir.fnomin_n,
            p0=optional("nompres"),
            v0=optional("longvl"),
            c_x=optional("longitudinal_stiffness"),
            c_y=optional("lateral_stiffness"),
            coefficients=types.MappingProxyType(tir.coefficients() | _structural(tir)),
            source=tir.source,
        )

    # ----------------------------------------------------------------- helpers
    @property
    def is_52(self) -> bool:
        """Whether this is an MF 5.2 (PAC2002) tyre."""
        return self.version == "5.2"

    def _c(self, key: str) -> float:
        """A coefficient, with the MF default (1 for scaling factors L*, else 0)."""
        return self.coefficients.get(key, 1.0 if key.startswith("L") else 0.0)

    def _need(self, what: str, *keys: str) -> None:
        missing = [k for k in keys if k not in self.coefficients]
        if missing:
            raise TirKeyError(f"{self.source}: {what} needs {', '.join(missing)} (not in file).")

    def _loads(self, fz: float | None, p: float | None) -> tuple[float, float, float, float]:
        """(Fz, Fz0', dfz, dpi): 4.E1, 4.E2a, 4.E2b."""
        fz = self.fz0 if fz is None else float(fz)
        if not (math.isfinite(fz) and fz > 0):
            raise ValueError(f"fz must be a positive load [N], got {fz!r}.")
        fz0p = self.fz0 * self._c("LFZO")  # 4.E1
        dfz = (fz - fz0p) / fz0p  # 4.E2a
        if p is None or self.is_52:
            return fz, fz0p, dfz, 0.0
        if self.p0 is None:
            raise TirKeyError(f"{self.source}: a pressure needs [OPERATING_CONDITIONS] NOMPRES.")
        if not (math.isfinite(p) and p > 0):
            raise ValueError(f"pressure must be positive [Pa], got {p!r}.")
        return fz, fz0p, dfz, (p - self.p0) / self.p0  # 4.E2b

    def _pressure(self, p: float | None) -> float | None:
        return self.p0 if p is None else p

    def _lmu_prime(self, key: str) -> float:
        """4.E8 (MF 6.x): the degressive friction factor of the vertical shifts."""
        if self.is_52:
            return self._c(key)
        lam = self._c(key)  # LMU* = LMU / (1 + LMUV Vs/V0) with LMUV = 0 (4.E7)
        return _A_MU * lam / (1.0 + (_A_MU - 1.0) * lam)

    # ----------------------------------------------------------------- longitudinal
    def fx0_factors(
        self, *, fz: float | None = None, p: float | None = None, gamma: float = 0.0
    ) -> dict[str, float]:
        """B, C, D, E (E: for kappa_x >= 0, ``E_neg`` below), SH, SV, K of Fx0 (4.E11-4.E18).

        ``K`` is the longitudinal slip stiffness Kxk = dFx0/dkappa [N] (4.E15).
        """
        self._need("Fx0", "PCX1", "PDX1", "PKX1")
        fz, _, dfz, dpi = self._loads(fz, self._pressure(p))
        c = self._c
        g = gamma * (c("LGAX") if self.is_52 else 1.0)
        cx = c("PCX1") * c("LCX")  # 4.E11
        mux = (c("PDX1") + c("PDX2") * dfz) * (1.0 - c("PDX3") * g**2) * c("LMUX")  # 4.E13
        mux *= 1.0 + c("PPX3") * dpi + c("PPX4") * dpi**2
        dx = mux * fz  # 4.E12 (zeta1 = 1)
        kxk = fz * (c("PKX1") + c("PKX2") * dfz) * math.exp(c("PKX3") * dfz) * c("LKX")  # 4.E15
        kxk *= 1.0 + c("PPX1") * dpi + c("PPX2") * dpi**2
        bx = kxk / (cx * dx + _EPS * _sgn(dx))  # 4.E16
        shx = (c("PHX1") + c("PHX2") * dfz) * c("LHX")  # 4.E17
        svx = fz * (c("PVX1") + c("PVX2") * dfz) * c("LVX") * self._lmu_prime("LMUX")  # 4.E18
        ex0 = (c("PEX1") + c("PEX2") * dfz + c("PEX3") * dfz**2) * c("LEX")  # 4.E14
        e_pos = min(ex0 * (1.0 - c("PEX4")), 1.0)
        e_neg = min(ex0 * (1.0 + c("PEX4")), 1.0)
        return dict(B=bx, C=cx, D=dx, E=e_pos, E_neg=e_neg, SH=shx, SV=svx, K=kxk, mu=mux)

    def fx0(
        self,
        kappa: np.ndarray | float,
        *,
        fz: float | None = None,
        p: float | None = None,
        gamma: float = 0.0,
    ) -> np.ndarray:
        """Pure longitudinal force Fx0(kappa) [N] (4.E9, kappa_x = kappa + SHx, 4.E10)."""
        f = self.fx0_factors(fz=fz, p=p, gamma=gamma)
        kx = np.asarray(kappa, dtype=float) + f["SH"]  # 4.E10
        e = np.where(kx >= 0, f["E"], f["E_neg"])
        return _mf(f["B"], f["C"], f["D"], e, kx) + f["SV"]  # 4.E9

    # ----------------------------------------------------------------- lateral
    def fy0_factors(
        self, *, fz: float | None = None, p: float | None = None, gamma: float = 0.0
    ) -> dict[str, float]:
        """B, C, D, SH, SV, K (= Kya), Kyg0 and the curvature parts of Fy0 (4.E20-4.E30).

        ``E = E0 (1 + E_g2 - E_sgn sgn(alpha_y))`` (4.E24); Kya [N/rad] (4.E25), Kyg0
        [N/rad] (4.E30; MF 5.2: see the module docstring).
        """
        self._need("Fy0", "PCY1", "PDY1", "PKY1", "PKY2")
        fz, fz0p, dfz, dpi = self._loads(fz, self._pressure(p))
        c = self._c
        lmuy_p = self._lmu_prime("LMUY")
        cy = c("PCY1") * c("LCY")  # 4.E21
        if self.is_52:
            g = gamma * c("LGAY")
            kya0 = c("PKY1") * fz0p * math.sin(2.0 * math.atan(fz / (c("PKY2") * fz0p)))
            kya0 *= c("LKY")  # the cornering stiffness at zero camber
            kya = kya0 * (1.0 - c("PKY3") * abs(g))
            shy = (c("PHY1") + c("PHY2") * dfz) * c("LHY") + c("PHY3") * g
            svy = fz * (
                (c("PVY1") + c("PVY2") * dfz) * c("LVY") + (c("PVY3") + c("PVY4") * dfz) * g
            )
            svy *= c("LMUY")
            kyg0 = (c("PHY3") * kya0 + fz * (c("PVY3") + c("PVY4") * dfz) * c("LMUY")) * c("LGAY")
            e_g2 = 0.0
        else:
            g = math.sin(gamma)  # gamma* (4.E4)
            pky4 = c("PKY4") if "PKY4" in self.coefficients else 2.0
            arg = fz / ((c("PKY2") + c("PKY5") * g**2) * (1.0 + c("PPY2") * dpi) * fz0p)
            kya = c("PKY1") * fz0p * (1.0 + c("PPY1") * dpi) * (1.0 - c("PKY3") * abs(g))
            kya *= math.sin(pky4 * math.atan(arg)) * c("LKY")  # 4.E25 (zeta3 = 1)
            kyg0 = fz * (c("PKY6") + c("PKY7") * dfz) * (1.0 + c("PPY5") * dpi) * c("LKYC")
            svyg = fz * (c("PVY3") + c("PVY4") * dfz) * g * c("LKYC") * lmuy_p  # 4.E28
            kya_p = kya + _EPS * _sgn(kya)  # 4.E39
            shy = (c("PHY1") + c("PHY2") * dfz) * c("LHY") + (kyg0 * g - svyg) / kya_p  # 4.E27
            svy = fz * (c("PVY1") + c("PVY2") * dfz) * c("LVY") * lmuy_p + svyg  # 4.E29
            e_g2 = c("PEY5") * g**2
        muy = (c("PDY1") + c("PDY2") * dfz) * (1.0 - c("PDY3") * g**2) * c("LMUY")  # 4.E23
        muy *= 1.0 + c("PPY3") * dpi + c("PPY4") * dpi**2
        dy = muy * fz  # 4.E22 (zeta2 = 1)
        by = kya / (cy * dy + _EPS * _sgn(dy))  # 4.E26
        e0 = (c("PEY1") + c("PEY2") * dfz) * c("LEY")
        e_sgn = c("PEY3") + c("PEY4") * g
        return dict(B=by, C=cy, D=dy, E0=e0, E_g2=e_g2, E_sgn=e_sgn, SH=shy, SV=svy, K=kya,
                    Kyg0=kyg0, mu=muy)  # fmt: skip

    def fy0(
        self,
        alpha: np.ndarray | float,
        *,
        gamma: float = 0.0,
        fz: float | None = None,
        p: float | None = None,
    ) -> np.ndarray:
        """Pure lateral force Fy0(alpha, gamma) [N] (4.E19; alpha_y = tan(alpha) + SHy)."""
        f = self.fy0_factors(fz=fz, p=p, gamma=gamma)
        return self._fy0_from(f, np.asarray(alpha, dtype=float))

    @staticmethod
    def _fy0_from(f: Mapping[str, float], alpha: np.ndarray) -> np.ndarray:
        ay = np.tan(alpha) + f["SH"]  # 4.E3 (alpha* = tan alpha), 4.E20
        e = np.minimum(f["E0"] * (1.0 + f["E_g2"] - f["E_sgn"] * np.where(ay >= 0, 1.0, -1.0)), 1)
        return _mf(f["B"], f["C"], f["D"], e, ay) + f["SV"]  # 4.E19, 4.E24

    # ----------------------------------------------------------------- aligning moment
    def trail_factors(
        self, *, fz: float | None = None, p: float | None = None, gamma: float = 0.0
    ) -> dict[str, float]:
        """Bt, Ct, Dt, SHt and the Et parts of the pneumatic trail (4.E35, 4.E41-4.E44)."""
        self._need("Mz0", "QBZ1", "QCZ1", "QDZ1")
        fz, fz0p, dfz, dpi = self._loads(fz, self._pressure(p))
        c = self._c
        g = gamma * c("LGAZ") if self.is_52 else math.sin(gamma)
        bt = (c("QBZ1") + c("QBZ2") * dfz + c("QBZ3") * dfz**2) * c("LKY") / c("LMUY")
        bt *= 1.0 + c("QBZ4") * g + c("QBZ5") * abs(g)  # A58 (5.2: the same form)
        dt = fz * (self.r0 / fz0p) * (c("QDZ1") + c("QDZ2") * dfz) * c("LTR")  # 4.E42
        dt *= (1.0 - c("PPZ1") * dpi) * (1.0 + c("QDZ3") * g + c("QDZ4") * g**2)  # A60
        sht = c("QHZ1") + c("QHZ2") * dfz + (c("QHZ3") + c("QHZ4") * dfz) * g  # 4.E35
        et0 = c("QEZ1") + c("QEZ2") * dfz + c("QEZ3") * dfz**2
        return dict(B=bt, C=c("QCZ1"), D=dt, SH=sht, E0=et0, E_a=c("QEZ4") + c("QEZ5") * g)

    def mz0(
        self,
        alpha: np.ndarray | float,
        *,
        gamma: float = 0.0,
        fz: float | None = None,
        p: float | None = None,
    ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """Pure-slip aligning moment: (Mz0 [N m], trail t [m], residual moment Mzr [N m]).

        Mz0 = -t Fy0 + Mzr (4.E31; MF 6.x: Fy0 at zero camber, 4.E32), t (4.E33, 4.E34,
        4.E44), Mzr (4.E36-4.E38, 4.E45-4.E47; MF 5.2: Dr without pressure and QDZ10/11).
        """
        alpha = np.asarray(alpha, dtype=float)
        tf = self.trail_factors(fz=fz, p=p, gamma=gamma)
        fy = self.fy0_factors(fz=fz, p=p, gamma=gamma)
        at = np.tan(alpha) + tf["SH"]  # 4.E34
        et = tf["E0"] * (1.0 + tf["E_a"] * (2.0 / math.pi) * np.arctan(tf["B"] * tf["C"] * at))
        et = np.minimum(et, 1.0)  # 4.E44
        bat = tf["B"] * at
        t = tf["D"] * np.cos(tf["C"] * np.arctan(bat - et * (bat - np.arctan(bat))))
        t = t * np.cos(alpha)  # 4.E33, cos'alpha = cos alpha at Vc = Vcx
        fy_trail = self._fy0_from(fy if self.is_52 else self.fy0_factors(fz=fz, p=p), alpha)
        kya_p = fy["K"] + _EPS * _sgn(fy["K"])  # 4.E39
        ar = np.tan(alpha) + fy["SH"] + fy["SV"] / kya_p  # 4.E37, 4.E38
        br = (
            self._c("QBZ9") * self._c("LKY") / self._c("LMUY")
            + self._c("QBZ10") * fy["B"] * fy["C"]
        )
        dr = self._residual_peak(fz=fz, p=p, gamma=gamma)
        dr = dr * (np.cos(alpha) if not self.is_52 else 1.0)  # 4.E47's cos'alpha
        mzr = dr * np.cos(np.arctan(br * ar))  # 4.E36 (Cr = 1)
        mzr = mzr * (np.cos(alpha) if self.is_52 else 1.0)  # PAC2002: Mzr ... cos(alpha)
        return -t * fy_trail + mzr, t, mzr

    def _residual_peak(self, *, fz: float | None, p: float | None, gamma: float) -> float:
        """Dr of 4.E47 without its cos'alpha [N m] (MF 5.2: its 5.2 form)."""
        fz, _, dfz, dpi = self._loads(fz, self._pressure(p))
        c = self._c
        if self.is_52:
            g = gamma * c("LGAZ")
            inner = (c("QDZ6") + c("QDZ7") * dfz) * c("LRES") + (c("QDZ8") + c("QDZ9") * dfz) * g
            return fz * self.r0 * inner * c("LMUY")
        g = math.sin(gamma)
        camber = (c("QDZ8") + c("QDZ9") * dfz) * (1.0 + c("PPZ2") * dpi)
        camber += (c("QDZ10") + c("QDZ11") * dfz) * abs(g)
        inner = (c("QDZ6") + c("QDZ7") * dfz) * c("LRES") + camber * g * c("LKZC")
        return fz * self.r0 * inner * c("LMUY")

    # ----------------------------------------------------------------- rolling resistance
    def my(
        self,
        *,
        fz: float | None = None,
        p: float | None = None,
        vx: float | None = None,
        fx: float = 0.0,
        gamma: float = 0.0,
    ) -> float:
        """Rolling resistance moment My [N m], negative rolling forward (A48; MF 5.2 form).

        ``vx`` defaults to LONGVL; ``p`` to NOMPRES.
        """
        self._need("My", "QSY1")
        fz, _, _, _ = self._loads(fz, None)
        vx = self.v0 if vx is None else vx
        if vx is None:
            raise TirKeyError(f"{self.source}: My needs a speed or [MODEL] LONGVL.")
        v0 = self.v0 if self.v0 is not None else vx
        c, fz0 = self._c, self.fz0
        sl = (
            c("QSY1") + c("QSY2") * fx / fz0 + c("QSY3") * abs(vx / v0) + c("QSY4") * (vx / v0) ** 4
        )
        if self.is_52:
            return -self.r0 * fz * sl * c("LMY")
        pp = self._pressure(p)
        ratio_p = 1.0 if pp is None or self.p0 is None else pp / self.p0
        sl += (c("QSY5") + c("QSY6") * fz / fz0) * gamma**2
        scale = (fz / fz0) ** c("QSY7") * ratio_p ** c("QSY8")
        return -self.r0 * fz0 * sl * scale * c("LMY")  # A48

    # ----------------------------------------------------------------- relaxation
    def relaxation_lengths(
        self, *, fz: float | None = None, p: float | None = None
    ) -> tuple[float, float, str]:
        """(sigma_kappa [m], sigma_alpha [m], method) at zero camber.

        MF 6.x: |Kxk| / c_x and |Kya| / c_y (Besselink 2010 eqs. 17-19, c from
        [STRUCTURAL]); MF 5.2, and MF 6.x without [STRUCTURAL] stiffnesses: the PTX/PTY
        forms (module docstring; the 6.x files keep these coefficients).

        Raises:
            TirKeyError: Neither [STRUCTURAL] stiffnesses (MF 6.x) nor PTX1/PTY1/PTY2.
        """
        fz_, fz0p, dfz, dpi = self._loads(fz, self._pressure(p))
        c = self._c
        if not self.is_52 and self.c_x is not None and self.c_y is not None:
            cx = self.c_x * (1 + c("PCFX1") * dfz + c("PCFX2") * dfz**2) * (1 + c("PCFX3") * dpi)
            cy = self.c_y * (1 + c("PCFY1") * dfz + c("PCFY2") * dfz**2) * (1 + c("PCFY3") * dpi)
            kxk = self.fx0_factors(fz=fz, p=p)["K"]
            kya = self.fy0_factors(fz=fz, p=p)["K"]
            return abs(kxk) / cx, abs(kya) / cy, "K/c (MF-Swift, Besselink 2010 eqs. 17-19)"
        if c("PTX1") == 0.0 or c("PTY1") == 0.0 or c("PTY2") == 0.0:
            if not self.is_52:
                raise TirKeyError(
                    f"{self.source}: MF {self.version} relaxation lengths need [STRUCTURAL] "
                    "LONGITUDINAL_STIFFNESS and LATERAL_STIFFNESS (sigma = K / c), or the "
                    "relaxation-length coefficients PTX1, PTY1, PTY2."
                )
            raise TirKeyError(
                f"{self.source}: MF 5.2 relaxation lengths need nonzero PTX1, PTY1 and PTY2."
            )
        sx = fz_ * (c("PTX1") + c("PTX2") * dfz) * math.exp(-c("PTX3") * dfz)
        sx *= self.r0 / self.fz0 * c("LSGKP")
        sy = c("PTY1") * math.sin(2.0 * math.atan(fz_ / (c("PTY2") * fz0p)))
        sy *= self.r0 * c("LFZO") * c("LSGAL")
        if self.is_52:
            return sx, sy, "PTX/PTY (MF 5.2 form)"
        # MF 6.x files keep the relaxation-length coefficients of the non-Swift transient.
        return sx, sy, "PTX/PTY (MF 5.2 form: the file has no [STRUCTURAL] for K / c)"


@dataclasses.dataclass(frozen=True, kw_only=True)
class SteadyState:
    """The Magic Formula's steady-state quantities at (FNOMIN, NOMPRES, zero camber).

    Signs are the file's (TYDEX/ISO W: Kya < 0 when PKY1 < 0).

    Attributes:
        version: The MF version.
        fz_n: The load, FNOMIN [N].
        pressure_pa: NOMPRES [Pa], or None.
        kxk_n: Longitudinal slip stiffness dFx0/dkappa (4.E15) [N].
        kya_n_per_rad: Cornering stiffness dFy0/dalpha* (4.E25) [N/rad].
        kyg0_n_per_rad: Camber stiffness dFy0/dgamma (4.E30; MF 5.2 form) [N/rad].
        trail_m: Pneumatic trail t at alpha = 0 (4.E33) [m].
        mzr_nm: Residual aligning moment Mzr at alpha = 0 (4.E36) [N m].
        sigma_kappa_m: Longitudinal relaxation length [m], or None.
        sigma_alpha_m: Lateral relaxation length [m], or None.
        relaxation_method: How the relaxation lengths were found (or why not).
        my_nm: Rolling resistance moment at LONGVL, Fx = 0 [N m].
        rolling_resistance_n: |My| / R0, the force at the unloaded radius [N].
        mu_x: Peak longitudinal friction Dx / Fz (4.E13) [-].
        mu_y: Peak lateral friction |Dy| / Fz (4.E23) [-].
        peak_fx_ratio: max |Fx0| / Fz over kappa in [-1, 1] [-].
        peak_fy_ratio: max |Fy0| / Fz over alpha in [-0.5, 0.5] rad [-].
    """

    version: str
    fz_n: float
    pressure_pa: float | None
    kxk_n: float
    kya_n_per_rad: float
    kyg0_n_per_rad: float
    trail_m: float
    mzr_nm: float
    sigma_kappa_m: float | None
    sigma_alpha_m: float | None
    relaxation_method: str
    my_nm: float | None
    rolling_resistance_n: float | None
    mu_x: float
    mu_y: float
    peak_fx_ratio: float
    peak_fy_ratio: float


def _peak(values: np.ndarray) -> float:
    """Largest |values| on a grid, refined by a parabola through the top three points."""
    a = np.abs(values)
    i = int(np.argmax(a))
    if 0 < i < len(a) - 1:
        y0, y1, y2 = a[i - 1], a[i], a[i + 1]
        den = y0 - 2 * y1 + y2
        if den < 0:
            return float(y1 - 0.125 * (y0 - y2) ** 2 / den)
    return float(a[i])


def steady_state(mf: MagicFormula) -> SteadyState:
    """The steady-state quantities of ``mf`` at (FNOMIN, NOMPRES, zero camber)."""
    fx = mf.fx0_factors()
    fy = mf.fy0_factors()
    _, t, mzr = mf.mz0(0.0)
    try:
        sx, sy, method = mf.relaxation_lengths()
    except TirKeyError as exc:
        sx = sy = None
        method = f"unavailable: {exc}"
    try:
        my = mf.my()
    except TirKeyError:
        my = None
    kappa = np.linspace(-1.0, 1.0, 8001)
    alpha = np.linspace(-0.5, 0.5, 8001)
    return SteadyState(
        version=mf.version,
        fz_n=mf.fz0,
        pressure_pa=mf.p0,
        kxk_n=fx["K"],
        kya_n_per_rad=fy["K"],
        kyg0_n_per_rad=fy["Kyg0"],
        trail_m=float(t),
        mzr_nm=float(mzr),
        sigma_kappa_m=sx,
        sigma_alpha_m=sy,
        relaxation_method=method,
        my_nm=my,
        rolling_resistance_n=None if my is None else abs(my) / mf.r0,
        mu_x=fx["mu"],
        mu_y=abs(fy["mu"]),
        peak_fx_ratio=_peak(mf.fx0(kappa)) / mf.fz0,
        peak_fy_ratio=_peak(mf.fy0(alpha)) / mf.fz0,
    )
