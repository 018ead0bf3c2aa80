"""The shipped passenger tyre (models/tyres/externdata_205_60R15.toml) corners like one.

Issue 31's passenger ranges at 3-4 kN (cornering stiffness 10-20 F_z per rad, pneumatic
trail at zero slip 15-45 mm, aligning) on the 205/60R15 calibrated from ExternData's public
MF 6.1 file, at its FNOMIN (4 kN) and LONGVL (60.12 km/h), through the command line.
"""

from __future__ import annotations

import contextlib
import io
import json
import pathlib

from tyremjc import cli

TYRE = pathlib.Path(__file__).parent.parent / "models" / "tyres" / "externdata_205_60R15.toml"


def test_cornering_stiffness_and_trail_in_the_passenger_range():
    argv = ["cornering", "--slip-angles-deg=0,1", "--params", str(TYRE), "--pretension",
            "equilibrium", "--load-n", "4000", "--speed-kmh", "60.12", "--duration", "0.6",
            "--window", "0.2", "--workers", "1", "--json"]  # fmt: skip
    out = io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(io.StringIO()):
        assert cli.main(argv) == 0
    result = json.loads(out.getvalue())
    c_fa = result["cornering_stiffness_n_per_rad"]
    trail = result["aligning_stiffness_nm_per_rad"] / c_fa
    # Measured (0.6 s runs): 19.57 F_z per rad and 16.48 mm (1.2 s runs: 19.80, 16.55 mm).
    assert 10.0 < c_fa / 4000.0 < 20.0
    assert 0.015 < trail < 0.045
    assert result["mz_nm"][1] > 0.0  # aligning: positive M_z at positive alpha (ISO)
