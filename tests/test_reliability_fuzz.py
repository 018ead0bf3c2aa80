"""Issue 20: a property-based fuzz of the parameter space through the command line.

Parameter sets log-uniform within a decade of Table 1 on every field (13 % of them make
eq. 3's ring unstable at n = 1), zeros where a field may be zero, every belt, small m; the
ring, the FE belt and both MuJoCo linearisations. Every outcome must be a result (strict,
finite JSON) or one line naming what to change, exit status 2: never a traceback type
(ZeroDivisionError, FloatingPointError, LinAlgError, ...), a RuntimeWarning (an error under
pytest here), a NaN in the output, or a hang (the deadline).
"""

from __future__ import annotations

import json
import math
import pathlib
import tempfile

import pytest
from hypothesis import HealthCheck
from hypothesis import given
from hypothesis import settings
from hypothesis import strategies as st

from tyremjc import cli
from tyremjc.params import TyreParams

_TABLE1 = TyreParams().to_dict()
_MAY_BE_ZERO = ("pressure", "radial_stiffness", "tangential_stiffness")
# What an error line may name as the thing to change.
_NAMES = (*_TABLE1, "-m", "--params", "--method", "method=", "timestep")
_TRACEBACK_TYPES = (
    "ZeroDivisionError",
    "FloatingPointError",
    "OverflowError",
    "RecursionError",
    "LinAlgError",
    "Traceback",
)


def _field(name: str) -> st.SearchStrategy[float]:
    scaled = st.floats(-1.0, 1.0).map(lambda e, v=_TABLE1[name]: v * 10.0**e)
    if name in _MAY_BE_ZERO:
        return st.one_of(st.just(0.0), scaled, scaled, scaled)
    return scaled


_PARAMS = st.fixed_dictionaries({name: _field(name) for name in _TABLE1})


def _check(argv: list[str], capsys) -> None:
    rc = cli.main(argv)
    out, err = capsys.readouterr()
    assert not any(t in err for t in _TRACEBACK_TYPES), err
    if rc == 0:
        doc = json.loads(out, parse_constant=lambda c: pytest.fail(f"{c} in {argv}"))
        freqs = [r["freq_hz"] for r in doc["modes"]]
        assert all(math.isfinite(f) and f >= 0 for f in freqs), argv
        rings = [r["ring_freq_hz"] for r in doc["modes"] if "ring_freq_hz" in r]
        assert all(f is None or (math.isfinite(f) and f >= 0) for f in rings), argv
        return
    assert rc == 2, (argv, err)
    (line,) = err.strip().splitlines()
    assert line.startswith(f"tyremjc {argv[0]}: error: ")
    assert any(name in line for name in _NAMES), line


@settings(
    max_examples=40,
    deadline=20_000,  # ms per example: a hang fails
    derandomize=True,
    suppress_health_check=[HealthCheck.function_scoped_fixture, HealthCheck.too_slow],
)
@given(
    values=_PARAMS,
    belt=st.sampled_from(("truss", "beam", "beamstring")),
    m=st.sampled_from((8, 12, 16)),
)
def test_every_parameter_set_gives_a_result_or_a_clear_error(values, belt, m, capsys):
    with tempfile.TemporaryDirectory() as folder:
        path = pathlib.Path(folder) / "p.json"
        path.write_text(json.dumps(values))
        # MuJoCo may warn inside mjd_transitionFD: its MUJOCO_LOG.TXT goes to the temporary
        # folder, not the checkout.
        with pytest.MonkeyPatch.context() as mp:
            mp.chdir(folder)
            _check(["ring", "--json", "--n-max", str(m // 2), "--params", str(path)], capsys)
            for method in ("fe", "transition", "inverse"):
                argv = ["modes", "--belt", belt, "-m", str(m), "--method", method, "--json"]
                _check([*argv, "--params", str(path)], capsys)
