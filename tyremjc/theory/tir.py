"""Read TNO MF-Tyre / MF-Swift tyre property files (``.tir``), MF 5.2, 6.1 and 6.2.

A ``.tir`` file is INI-like text (the ADAMS TeimOrbit format)::

    [UNITS]
    LENGTH                   = 'meter'       $ a comment after a dollar sign
    [MODEL]
    FITTYP                   = 62
    ! a whole-line comment
    [DIMENSION]
    UNLOADED_RADIUS          = 0.3135

``[SECTION]`` headers, ``KEY = value`` lines (numbers, Fortran ``1.0D+03`` exponents, quoted
strings), ``$`` / ``!`` comments (whole-line or after a value) and table sections (``[SHAPE]``,
``[DEFLECTION_LOAD_CURVE]``: rows of numbers, an optional ``{column names}`` line) are read.
:func:`read_tir` keeps every section as read and :class:`TirFile` converts what the calibration
needs to SI with the file's ``[UNITS]`` section (``LENGTH``, ``FORCE``, ``ANGLE``, ``MASS``,
``TIME`` and the optional ``PRESSURE``; a pressure without ``PRESSURE`` is in FORCE/LENGTH^2).
The Magic Formula coefficients (``[LONGITUDINAL_COEFFICIENTS]`` ...) are dimensionless in SI
and radians and are returned unconverted (see :mod:`tyremjc.theory.magic_formula`).

The MF version (:attr:`TirFile.mf_version`) comes from ``[MODEL] FITTYP`` (5, 6, 21: MF 5.2 /
PAC2002; 61: MF 6.1; 62: MF 6.2) or, without FITTYP, ``PROPERTY_FILE_FORMAT`` (``'PAC2002'``,
``'MF61'``, ``'MF62'``). A missing section is fine until a quantity in it is asked for; then a
:class:`TirKeyError` names the section and key. A malformed file raises :class:`TirFormatError`,
one line, with the line number. Reading is bounded: regular files up to :data:`MAX_BYTES` only.
"""

from __future__ import annotations

import dataclasses
import math
import os
import re
import stat
import types
from collections.abc import Mapping
from typing import Any

__all__ = [
    "MAX_BYTES",
    "MF_VERSIONS",
    "TirFile",
    "TirFormatError",
    "TirKeyError",
    "parse_tir",
    "read_tir",
]

#: Largest file :func:`read_tir` reads [bytes]; real property files are 10-60 kB.
MAX_BYTES = 1_000_000
#: Longest line accepted [characters].
MAX_LINE = 4096
#: The Magic Formula versions this reader knows.
MF_VERSIONS = ("5.2", "6.1", "6.2")
_FITTYP = {5: "5.2", 6: "5.2", 21: "5.2", 61: "6.1", 62: "6.2"}
_FORMATS = {"PAC2002": "5.2", "MF_05": "5.2", "MF52": "5.2", "MF61": "6.1", "MF_61": "6.1"}
_FORMATS |= {"MF62": "6.2", "MF_62": "6.2", "MF6.1": "6.1", "MF6.2": "6.2"}

# Unit names of the [UNITS] section -> factor to SI.
_UNITS: dict[str, dict[str, float]] = {
    "LENGTH": {
        "meter": 1.0, "metre": 1.0, "m": 1.0, "millimeter": 1e-3, "millimetre": 1e-3,
        "mm": 1e-3, "centimeter": 1e-2, "centimetre": 1e-2, "cm": 1e-2, "kilometer": 1e3,
        "km": 1e3, "inch": 0.0254, "in": 0.0254, "foot": 0.3048, "ft": 0.3048,
    },
    "FORCE": {
        "newton": 1.0, "n": 1.0, "kilonewton": 1e3, "kn": 1e3, "pound_force": 4.4482216152605,
        "lbf": 4.4482216152605, "kilogram_force": 9.80665, "kgf": 9.80665,
    },
    "ANGLE": {
        "radian": 1.0, "radians": 1.0, "rad": 1.0, "degree": math.pi / 180.0,
        "degrees": math.pi / 180.0, "deg": math.pi / 180.0,
    },
    "MASS": {
        "kg": 1.0, "kilogram": 1.0, "gram": 1e-3, "g": 1e-3, "tonne": 1e3, "megagram": 1e3,
        "pound_mass": 0.45359237, "lbm": 0.45359237, "slug": 14.59390294,
    },
    "TIME": {
        "second": 1.0, "seconds": 1.0, "sec": 1.0, "s": 1.0, "millisecond": 1e-3, "ms": 1e-3,
        "minute": 60.0, "min": 60.0, "hour": 3600.0, "h": 3600.0,
    },
    "PRESSURE": {
        "pascal": 1.0, "pa": 1.0, "kilopascal": 1e3, "kpa": 1e3, "megapascal": 1e6,
        "mpa": 1e6, "bar": 1e5, "psi": 6894.757293168, "n/m^2": 1.0,
    },
}  # fmt: skip

# Dimension of each dimensional key: exponents of (LENGTH, FORCE, ANGLE, MASS, TIME, PRESSURE).
_L, _F, _A, _M, _T, _P = (dict(LENGTH=1), dict(FORCE=1), dict(ANGLE=1), dict(MASS=1),
                          dict(TIME=1), dict(PRESSURE=1))  # fmt: skip
_DIMS: dict[str, dict[str, int]] = {
    **dict.fromkeys(("UNLOADED_RADIUS", "WIDTH", "RIM_RADIUS", "RIM_WIDTH", "BOTTOM_OFFST",
                     "BOTTOMING_RADIUS"), _L),
    **dict.fromkeys(("FNOMIN", "FZMIN", "FZMAX"), _F),
    **dict.fromkeys(("VERTICAL_STIFFNESS", "LONGITUDINAL_STIFFNESS", "LATERAL_STIFFNESS",
                     "BOTTOM_STIFF"), {"FORCE": 1, "LENGTH": -1}),
    "VERTICAL_DAMPING": {"FORCE": 1, "TIME": 1, "LENGTH": -1},
    "YAW_STIFFNESS": {"FORCE": 1, "LENGTH": 1, "ANGLE": -1},
    **dict.fromkeys(("LONGVL", "VXLOW"), {"LENGTH": 1, "TIME": -1}),
    **dict.fromkeys(("FREQ_LONG", "FREQ_LAT", "FREQ_YAW", "FREQ_WINDUP"), {"TIME": -1}),
    **dict.fromkeys(("NOMPRES", "INFLPRES", "IP", "IP_NOM", "PRESMIN", "PRESMAX"), _P),
    **dict.fromkeys(("MASS", "BELT_MASS", "MBELT"), _M),
    **dict.fromkeys(("IXX", "IYY", "BELT_IXX", "BELT_IYY"), {"MASS": 1, "LENGTH": 2}),
    "GRAVITY": {"LENGTH": 1, "TIME": -2},
    **dict.fromkeys(("ALPMIN", "ALPMAX", "CAMMIN", "CAMMAX"), _A),
    **dict.fromkeys(("ASPECT_RATIO", "KPUMIN", "KPUMAX"), {}),
}  # fmt: skip

# Typed accessors: name -> the (section, key) places it is found, first match wins.
_PLACES: dict[str, tuple[tuple[str, str], ...]] = {
    "unloaded_radius": (("DIMENSION", "UNLOADED_RADIUS"),),
    "width": (("DIMENSION", "WIDTH"),),
    "aspect_ratio": (("DIMENSION", "ASPECT_RATIO"),),
    "rim_radius": (("DIMENSION", "RIM_RADIUS"),),
    "nompres": (("OPERATING_CONDITIONS", "NOMPRES"), ("TIRE_CONDITIONS", "IP_NOM")),
    "inflpres": (("OPERATING_CONDITIONS", "INFLPRES"), ("TIRE_CONDITIONS", "IP")),
    "fnomin": (("VERTICAL", "FNOMIN"),),
    "longvl": (("MODEL", "LONGVL"),),
    # MF-Swift 6.x: [INERTIA] BELT_MASS; MF 5.2 / PAC2002 (and 6.1) files: MBELT, the belt
    # mass of the gyroscopic torque term (QTZ1), in [ALIGNING_COEFFICIENTS].
    "belt_mass": (("INERTIA", "BELT_MASS"), ("ALIGNING_COEFFICIENTS", "MBELT")),
    "vertical_stiffness": (("VERTICAL", "VERTICAL_STIFFNESS"),),
    "longitudinal_stiffness": (("STRUCTURAL", "LONGITUDINAL_STIFFNESS"),),
    "lateral_stiffness": (("STRUCTURAL", "LATERAL_STIFFNESS"),),
    "yaw_stiffness": (("STRUCTURAL", "YAW_STIFFNESS"),),
    "freq_long": (("STRUCTURAL", "FREQ_LONG"),),
    "freq_lat": (("STRUCTURAL", "FREQ_LAT"),),
    "freq_yaw": (("STRUCTURAL", "FREQ_YAW"),),
    "freq_windup": (("STRUCTURAL", "FREQ_WINDUP"),),
}

#: Sections holding Magic Formula coefficients (dimensionless, SI and radians).
COEFFICIENT_SECTIONS = (
    "SCALING_COEFFICIENTS",
    "LONGITUDINAL_COEFFICIENTS",
    "LATERAL_COEFFICIENTS",
    "ALIGNING_COEFFICIENTS",
    "ROLLING_COEFFICIENTS",
    "OVERTURNING_COEFFICIENTS",
    "TURNSLIP_COEFFICIENTS",
)

_SECTION_RE = re.compile(r"\[([A-Za-z0-9_]+)\]")
_KEY_RE = re.compile(r"[A-Za-z_][A-Za-z0-9_]*")
_NUMBER_RE = re.compile(r"[+-]?(\d+\.?\d*|\.\d+)([eEdD][+-]?\d+)?")


class TirFormatError(ValueError):
    """A ``.tir`` file that cannot be read: the message names the file and the line."""


class TirKeyError(KeyError):
    """A quantity asked of a ``.tir`` file that the file does not have (section and key)."""

    def __str__(self) -> str:
        """The message, unquoted (KeyError quotes it): one plain line."""
        return str(self.args[0]) if self.args else ""


@dataclasses.dataclass(frozen=True, kw_only=True)
class TirFile:
    """A tyre property file as read, with SI accessors for the calibration's quantities.

    Attributes:
        source: Where the text came from (a path or ``"<string>"``).
        sections: ``{SECTION: {KEY: value}}`` in file order, values as written (``float`` or
            ``str``; keys and section names upper case), read-only.
        tables: ``{SECTION: ((x, y, ...), ...)}`` for table sections such as ``[SHAPE]``.
        units: ``{LENGTH|FORCE|ANGLE|MASS|TIME|PRESSURE: factor}``, each the SI value of one
            file unit [SI per file unit]; 1 where ``[UNITS]`` is missing or silent.
        lines: ``{(SECTION, KEY): line number}`` [-] (1-based), for messages.
    """

    source: str
    sections: Mapping[str, Mapping[str, float | str]]
    tables: Mapping[str, tuple[tuple[float, ...], ...]]
    units: Mapping[str, float]
    lines: Mapping[tuple[str, str], int]

    # ---------------------------------------------------------------- raw look-ups
    def has(self, section: str, key: str) -> bool:
        """Whether ``[section] key`` is in the file."""
        return key in self.sections.get(section, {})

    def value(self, section: str, key: str) -> float | str:
        """The value of ``[section] key`` as written (no unit conversion).

        Raises:
            TirKeyError: The section or the key is missing (the message names both).
        """
        if section not in self.sections:
            raise TirKeyError(f"{self.source}: no [{section}] section (needed for {key}).")
        values = self.sections[section]
        if key not in values:
            raise TirKeyError(f"{self.source}: [{section}] has no {key}.")
        return values[key]

    def number(self, section: str, key: str) -> float:
        """``[section] key`` as a finite number, unconverted (coefficients, ratios)."""
        value = self.value(section, key)
        if not isinstance(value, float):
            line = self.lines.get((section, key), 0)
            raise TirFormatError(
                f"{self.source}:{line}: [{section}] {key} must be a number, got {value!r}."
            )
        return value

    def si(self, section: str, key: str) -> float:
        """``[section] key`` converted to SI with the file's ``[UNITS]``.

        Raises:
            TirKeyError: The key is missing.
            ValueError: The key has no known dimension (a coefficient: use :meth:`number`).
        """
        if key not in _DIMS:
            raise ValueError(f"{key} has no known unit; coefficients are read with number().")
        factor = 1.0
        for base, power in _DIMS[key].items():
            factor *= self._unit(base) ** power
        return self.number(section, key) * factor

    def _unit(self, base: str) -> float:
        if base == "PRESSURE" and "PRESSURE" not in self.units:
            return self._unit("FORCE") / self._unit("LENGTH") ** 2
        return self.units.get(base, 1.0)

    def quantity(self, name: str) -> float:
        """A calibration quantity by accessor name (e.g. ``"freq_lat"``), in SI.

        Raises:
            TirKeyError: None of the places the quantity may be written is in the file.
        """
        places = _PLACES[name]
        for section, key in places:
            if self.has(section, key):
                return self.si(section, key)
        where = " or ".join(f"[{s}] {k}" for s, k in places)
        missing = [s for s, _ in places if s not in self.sections]
        note = f" (the file has no {', '.join(f'[{s}]' for s in missing)})" if missing else ""
        raise TirKeyError(f"{self.source}: {name} needs {where}{note}.")

    def optional(self, name: str) -> float | None:
        """A typed accessor's value by its name (e.g. ``"freq_lat_hz"``), None if missing."""
        try:
            return float(getattr(self, name))
        except TirKeyError:
            return None

    # ---------------------------------------------------------------- typed accessors
    @property
    def unloaded_radius_m(self) -> float:
        """[DIMENSION] UNLOADED_RADIUS, the free tyre radius R0 [m]."""
        return self.quantity("unloaded_radius")

    @property
    def width_m(self) -> float:
        """[DIMENSION] WIDTH, the nominal section width [m]."""
        return self.quantity("width")

    @property
    def aspect_ratio(self) -> float:
        """[DIMENSION] ASPECT_RATIO, section height / width [-]."""
        return self.quantity("aspect_ratio")

    @property
    def rim_radius_m(self) -> float:
        """[DIMENSION] RIM_RADIUS, the nominal rim radius [m]."""
        return self.quantity("rim_radius")

    @property
    def nompres_pa(self) -> float:
        """[OPERATING_CONDITIONS] NOMPRES (PAC2002: [TIRE_CONDITIONS] IP_NOM) [Pa]."""
        return self.quantity("nompres")

    @property
    def inflpres_pa(self) -> float:
        """[OPERATING_CONDITIONS] INFLPRES (PAC2002: [TIRE_CONDITIONS] IP) [Pa]."""
        return self.quantity("inflpres")

    @property
    def fnomin_n(self) -> float:
        """[VERTICAL] FNOMIN, the nominal load Fz0 [N]."""
        return self.quantity("fnomin")

    @property
    def longvl_mps(self) -> float:
        """[MODEL] LONGVL, the measurement speed V0 [m/s]."""
        return self.quantity("longvl")

    @property
    def belt_mass_kg(self) -> float:
        """[INERTIA] BELT_MASS (MF-Swift) or [ALIGNING_COEFFICIENTS] MBELT [kg]."""
        return self.quantity("belt_mass")

    @property
    def vertical_stiffness_n_per_m(self) -> float:
        """[VERTICAL] VERTICAL_STIFFNESS, at FNOMIN and NOMPRES [N/m]."""
        return self.quantity("vertical_stiffness")

    @property
    def longitudinal_stiffness_n_per_m(self) -> float:
        """[STRUCTURAL] LONGITUDINAL_STIFFNESS, overall carcass c_x (MF-Swift) [N/m]."""
        return self.quantity("longitudinal_stiffness")

    @property
    def lateral_stiffness_n_per_m(self) -> float:
        """[STRUCTURAL] LATERAL_STIFFNESS, overall carcass c_y (MF-Swift) [N/m]."""
        return self.quantity("lateral_stiffness")

    @property
    def yaw_stiffness_nm_per_rad(self) -> float:
        """[STRUCTURAL] YAW_STIFFNESS, overall carcass c_psi (MF-Swift) [N m/rad]."""
        return self.quantity("yaw_stiffness")

    @property
    def freq_long_hz(self) -> float:
        """[STRUCTURAL] FREQ_LONG, undamped fore-aft and vertical belt mode [Hz]."""
        return self.quantity("freq_long")

    @property
    def freq_lat_hz(self) -> float:
        """[STRUCTURAL] FREQ_LAT, undamped lateral belt mode [Hz]."""
        return self.quantity("freq_lat")

    @property
    def freq_yaw_hz(self) -> float:
        """[STRUCTURAL] FREQ_YAW, undamped yaw and camber belt mode [Hz]."""
        return self.quantity("freq_yaw")

    @property
    def freq_windup_hz(self) -> float:
        """[STRUCTURAL] FREQ_WINDUP, undamped wind-up (rotational) belt mode [Hz]."""
        return self.quantity("freq_windup")

    # ---------------------------------------------------------------- model and coefficients
    @property
    def mf_version(self) -> str:
        """``"5.2"``, ``"6.1"`` or ``"6.2"``, from [MODEL] FITTYP or PROPERTY_FILE_FORMAT.

        Raises:
            TirKeyError: The file says neither.
            TirFormatError: The file names a version this reader does not know.
        """
        model = self.sections.get("MODEL", {})
        if "FITTYP" in model:
            fittyp = model["FITTYP"]
            if isinstance(fittyp, float) and fittyp.is_integer() and int(fittyp) in _FITTYP:
                return _FITTYP[int(fittyp)]
            line = self.lines.get(("MODEL", "FITTYP"), 0)
            raise TirFormatError(
                f"{self.source}:{line}: [MODEL] FITTYP = {fittyp!r} is not a known Magic "
                "Formula version (5, 6 or 21: MF 5.2; 61: MF 6.1; 62: MF 6.2)."
            )
        fmt = model.get("PROPERTY_FILE_FORMAT")
        if isinstance(fmt, str) and fmt.strip().upper() in _FORMATS:
            return _FORMATS[fmt.strip().upper()]
        raise TirKeyError(
            f"{self.source}: cannot tell the Magic Formula version: [MODEL] has no FITTYP "
            f"(5/6/21, 61, 62) and PROPERTY_FILE_FORMAT is {fmt!r} (known: "
            f"{', '.join(sorted(_FORMATS))})."
        )

    def coefficients(self) -> dict[str, float]:
        """All numeric keys of the coefficient sections (:data:`COEFFICIENT_SECTIONS`) [-].

        Unconverted: the Magic Formula coefficients are dimensionless in SI and radians.
        A key written in two coefficient sections with two values is an error.
        """
        out: dict[str, float] = {}
        for section in COEFFICIENT_SECTIONS:
            for key, value in self.sections.get(section, {}).items():
                if not isinstance(value, float):
                    continue
                if key in out and out[key] != value:
                    raise TirFormatError(
                        f"{self.source}:{self.lines.get((section, key), 0)}: {key} = {value} "
                        f"differs from its value {out[key]} in another coefficient section."
                    )
                out[key] = value
        return out

    def angle_in_radians(self) -> bool:
        """Whether the file's ANGLE unit is the radian (the coefficients assume it)."""
        return self._unit("ANGLE") == 1.0


# ==================================================================== parsing
def read_tir(path: str | os.PathLike[str], *, max_bytes: int = MAX_BYTES) -> TirFile:
    """Read a ``.tir`` property file.

    Args:
        path: The file: a regular file of at most ``max_bytes`` bytes.
        max_bytes: The size limit [bytes] (> 0).

    Raises:
        TirFormatError: Not a regular file, too large, binary, or malformed (with the line).
        FileNotFoundError: No such file.
    """
    name = os.fspath(path)
    st = os.stat(name)
    if not stat.S_ISREG(st.st_mode):
        raise TirFormatError(f"{name}: not a regular file; a .tir property file is text.")
    if st.st_size > max_bytes:
        raise TirFormatError(
            f"{name}: {st.st_size} bytes, over the {max_bytes}-byte limit of a property file."
        )
    with open(name, "rb") as fh:
        data = fh.read(max_bytes + 1)
    if len(data) > max_bytes:
        raise TirFormatError(f"{name}: over the {max_bytes}-byte limit of a property file.")
    return parse_tir(_decode(data, name), source=name)


def _decode(data: bytes, source: str) -> str:
    if b"\x00" in data:
        raise TirFormatError(f"{source}: binary data (a NUL byte); a .tir file is text.")
    try:
        return data.decode("utf-8-sig")
    except UnicodeDecodeError:
        return data.decode("latin-1")  # older property files: Latin-1 comments


def parse_tir(text: str, *, source: str = "<string>") -> TirFile:
    """Parse the text of a ``.tir`` property file (see the module docstring).

    Raises:
        TirFormatError: A malformed line (the message has ``source:line``).
    """
    sections: dict[str, dict[str, float | str]] = {}
    tables: dict[str, list[tuple[float, ...]]] = {}
    lines: dict[tuple[str, str], int] = {}
    section: str | None = None
    for number, raw in enumerate(text.splitlines(), start=1):
        where = f"{source}:{number}"
        if len(raw) > MAX_LINE:
            raise TirFormatError(f"{where}: line over {MAX_LINE} characters.")
        line = raw.strip()
        if not line or line[0] in "$!":
            continue
        if line.startswith("["):
            section = _section_header(line, where)
            sections.setdefault(section, {})
            continue
        if section is None:
            raise TirFormatError(f"{where}: {line[:40]!r} before any [SECTION] header.")
        if "=" in _strip_comment(line):
            key, value = _key_value(line, where)
            if key in sections[section]:
                first = lines[(section, key)]
                raise TirFormatError(f"{where}: [{section}] {key} again (first on line {first}).")
            sections[section][key] = value
            lines[(section, key)] = number
        else:
            _table_row(line, section, tables, where)
    units = _units(sections, lines, source)
    return TirFile(
        source=source,
        sections=types.MappingProxyType(
            {name: types.MappingProxyType(values) for name, values in sections.items()}
        ),
        tables=types.MappingProxyType({k: tuple(v) for k, v in tables.items()}),
        units=types.MappingProxyType(units),
        lines=types.MappingProxyType(lines),
    )


def _section_header(line: str, where: str) -> str:
    head = _strip_comment(line).strip()
    match = _SECTION_RE.fullmatch(head)
    if match is None:
        raise TirFormatError(f"{where}: bad section header {line[:40]!r} (expected [NAME]).")
    return match.group(1).upper()


def _strip_comment(text: str) -> str:
    """``text`` up to its first ``$`` or ``!`` outside quotes."""
    quote = ""
    for i, ch in enumerate(text):
        if quote:
            quote = "" if ch == quote else quote
        elif ch in "'\"":
            quote = ch
        elif ch in "$!":
            return text[:i]
    return text


def _key_value(line: str, where: str) -> tuple[str, float | str]:
    body = _strip_comment(line)
    key, _, rest = body.partition("=")
    key, rest = key.strip(), rest.strip()
    if _KEY_RE.fullmatch(key) is None:
        raise TirFormatError(f"{where}: bad key {key[:40]!r} (letters, digits, underscores).")
    return key.upper(), _parse_value(rest, where, key.upper())


def _parse_value(text: str, where: str, key: str) -> float | str:
    if not text:
        raise TirFormatError(f"{where}: {key} has no value.")
    if text[0] in "'\"":
        if len(text) < 2 or text[-1] != text[0]:
            raise TirFormatError(f"{where}: {key}: unterminated string {text[:40]!r}.")
        return text[1:-1]
    if _NUMBER_RE.fullmatch(text) is None:
        raise TirFormatError(f"{where}: {key} = {text[:40]!r} is not a number or a quoted string.")
    value = float(text.replace("d", "e").replace("D", "e"))
    if not math.isfinite(value):
        raise TirFormatError(f"{where}: {key} = {text[:40]!r} is not finite.")
    return value


def _table_row(line: str, section: str, tables: dict[str, list[Any]], where: str) -> None:
    body = _strip_comment(line).strip()
    if not body or (body.startswith("{") and body.endswith("}")):
        return  # a column-name line such as {pen fz}
    cells = body.split()
    if not all(_NUMBER_RE.fullmatch(c) for c in cells):
        raise TirFormatError(
            f"{where}: [{section}]: {line[:40]!r} is neither KEY = value nor a row of numbers."
        )
    row = tuple(float(c.replace("d", "e").replace("D", "e")) for c in cells)
    tables.setdefault(section, []).append(row)


def _units(
    sections: Mapping[str, Mapping[str, float | str]],
    lines: Mapping[tuple[str, str], int],
    source: str,
) -> dict[str, float]:
    out: dict[str, float] = {}
    for base, names in _UNITS.items():
        value = sections.get("UNITS", {}).get(base)
        if value is None:
            continue
        name = str(value).strip().lower()
        if name not in names:
            line = lines.get(("UNITS", base), 0)
            known = ", ".join(sorted(names))
            raise TirFormatError(
                f"{source}:{line}: [UNITS] {base} = {value!r} is not a known unit ({known})."
            )
        out[base] = names[name]
    return out
