import json

import numpy as np


def test_inflation_study_script(tmp_path, load_script):
    assert (
        load_script("inflation_study").main(["--out", str(tmp_path), "-m", "16", "--dpi", "40"])
        == 0
    )
    for name in (
        "fig11_inflation_equilibria.png",
        "fig12a_sidewall_stiffness.png",
        "fig12b_pressure_modes.png",
        "pretension_options.png",
    ):
        assert (tmp_path / name).stat().st_size > 1000
    data = json.loads((tmp_path / "inflation_study.json").read_text())
    kr = [r["radial_stiffness"] for r in data["inflation"]]
    assert np.all(np.diff(kr) > 0)
    # The inflated-state pretension leaves the torsional mode at the ring's sqrt(kt/mu).
    np.testing.assert_allclose(data["radial_hz_inflated"][0], data["ring_radial_hz"][0], rtol=1e-3)
    # The linear string does not (the paper's section 3.3 caveat): about +8 %.
    assert data["radial_hz_string"][0] / data["ring_radial_hz"][0] > 1.05
