"""The report renders in a real browser.

Headless Chromium takes a screenshot; every image must decode and no script may fail.

CI installs Debian's chromium (``.ci/run``) and sets ``ROTORLAB_REQUIRE_BROWSER=1``, so
there the test fails instead of skipping when the browser is missing.  With
``ROTORLAB_UPDATE_DOCS=1`` the full study's screenshot (``-m slow``) is copied to
``docs/report-screenshot.png``.
"""

from __future__ import annotations

import os
import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking"]


def _browser():
    exe = shutil.which("chromium") or shutil.which("chromium-browser")
    if exe is None:
        if os.environ.get("ROTORLAB_REQUIRE_BROWSER"):
            pytest.fail("chromium is required (ROTORLAB_REQUIRE_BROWSER) but not installed")
        pytest.skip("chromium not installed (CI installs it)")
    return exe


def render(report: Path, shot: Path, height: int = 4000) -> tuple[str, str]:
    """Screenshot ``report`` and return (the DOM after load, the browser's log)."""
    exe = _browser()
    url = report.resolve().as_uri()
    common = [exe, *FLAGS, "--virtual-time-budget=5000", "--enable-logging=stderr", "--v=0"]
    subprocess.run([*common, f"--window-size=1100,{height}", f"--screenshot={shot}", url],
                   check=True, capture_output=True, timeout=120)  # fmt: skip
    dom = subprocess.run([*common, "--dump-dom", url], check=True, capture_output=True,
                         text=True, timeout=120)  # fmt: skip
    return dom.stdout, dom.stderr


def check_render(report: Path, shot: Path, height: int = 4000):
    dom, log = render(report, shot, height)
    m = re.search(r'data-images="(\d+)/(\d+)"', dom)
    assert m, "the page's load check did not run"
    assert int(m.group(1)) == int(m.group(2)) > 0, m.group(0)
    # The page writes nothing to the console: any console line is a script error.
    messages = [line for line in log.splitlines() if ":CONSOLE" in line]
    assert not messages, messages
    import matplotlib.image

    img = matplotlib.image.imread(shot)
    assert img.shape[0] > 1000 and img.shape[1] >= 1000
    assert float(np.std(img[..., :3])) > 0.05  # not blank
    # most of it is the white page, and there are non-white pixels all the way down
    rows_with_ink = np.mean(np.min(img[..., :3], axis=(1, 2)) < 0.9)
    assert rows_with_ink > 0.2
    return dom


def check_claims(dom: str) -> None:
    """Check the seed-claims table as the browser has it: 11 rows, every value with its unit."""
    section = dom.split("Seed claims vs this run", 1)[1].split("<h2>", 1)[0]
    values = re.findall(r'<span class="v"><small>[^<]*:</small> ([^<]*)</span>', section)
    assert len(values) >= 11 * 2, len(values)
    # a ratio "1.09x", a change "-14 %", an angle or a rate with its unit; a pair names its parts
    assert all(re.search(r"(x| %| deg| 1/s)$", v) for v in values), values
    assert any(v.startswith("smart ") and ", baseline " in v for v in values)
    assert section.count("<tr>") == 12  # the header and the 11 claims


def test_report_renders_headless(smoke_study, tmp_path):
    shot = tmp_path / "report.png"
    check_claims(check_render(smoke_study / "report.html", shot))


def test_a_users_study_renders_without_the_claims(smoke_study, tmp_path):
    """The same cases as a user's own study (no ``seed_claims = true``): no claims table."""
    import json

    from rotorlab.results.study_report import write_outputs

    results = json.loads((smoke_study / "results.json").read_text())
    del results["seed_claims"]
    results["study"] = "my-two-rotors"
    write_outputs(results, tmp_path / "out")
    dom = check_render(tmp_path / "out" / "report.html", tmp_path / "report.png")
    assert "Study my-two-rotors" in dom
    assert "Seed claims" not in dom and "claims agree" not in dom and 'class="v"' not in dom


@pytest.mark.slow
def test_full_seed_study_report_renders(tmp_path):
    """The README's main job, full size: its report renders (and gives the docs' picture)."""
    from rotorlab.cli import main

    assert main(["study", "-o", str(tmp_path)]) == 0
    shot = tmp_path / "report.png"
    check_claims(check_render(tmp_path / "report.html", shot, height=7600))
    if os.environ.get("ROTORLAB_UPDATE_DOCS"):
        shutil.copy(shot, Path(__file__).parents[2] / "docs" / "report-screenshot.png")
