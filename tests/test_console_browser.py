"""The operator console in a real browser: Debian's chromium driven by Playwright.

``uavgent serve police-chase-1 --port P --no-browser`` and ``uavgent replay RUN --port P
--no-browser`` run as subprocesses on 127.0.0.1.  Without chromium or the playwright package
the tests skip, or fail when ``UAVGENT_REQUIRE_BROWSER=1`` (CI).  ``UAVGENT_CONSOLE_SCREENSHOT``
names a file to copy the live page's screenshot to (how docs/console.png is made).
"""

from __future__ import annotations

import base64
import io
import json
import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import numpy as np
import pytest
from console_fps import CHROMIUM, FLAGS  # Debian's chromium and its offline launch flags
from test_console import short_run

REQUIRED = os.environ.get("UAVGENT_REQUIRE_BROWSER") == "1"
WAIT_MS = 60_000  # upper bound on any wait (never asserted as a duration)
BACKGROUND = np.array([13, 17, 23])  # the view's clear colour, #0d1117


def _missing() -> str | None:
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        return "the playwright package is not installed (pip install playwright)"
    if not Path(CHROMIUM).exists():
        return f"{CHROMIUM} is missing (apt-get install -y chromium)"
    return None


@pytest.fixture(scope="module")
def browser():
    why = _missing()
    if why is not None:
        if REQUIRED:
            pytest.fail(f"UAVGENT_REQUIRE_BROWSER=1 but {why}")
        pytest.skip(why)
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        yield b
        b.close()


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def uavgent_exe() -> list[str]:
    script = Path(sys.executable).with_name("uavgent")
    return [str(script)] if script.exists() else [sys.executable, "-m", "uavgent.cli"]


class Served:
    """A ``uavgent serve|replay`` subprocess on 127.0.0.1 and a free port."""

    def __init__(self, args: list[str], log: Path) -> None:
        self.port = free_port()
        self.url = f"http://127.0.0.1:{self.port}/"
        self.log = log
        self.proc = subprocess.Popen(
            [*uavgent_exe(), *args, "--port", str(self.port), "--no-browser"],
            stdout=log.open("w"),
            stderr=subprocess.STDOUT,
        )
        end = time.monotonic() + WAIT_MS / 1000
        while time.monotonic() < end:
            if self.proc.poll() is not None:
                pytest.fail(f"the server exited: {log.read_text()[-2000:]}")
            try:
                self.state()
                return
            except OSError:
                time.sleep(0.1)
        pytest.fail("the server did not start")

    def state(self) -> dict:
        with urllib.request.urlopen(self.url + "api/state", timeout=5) as r:
            return json.loads(r.read())

    def stop(self) -> None:
        self.proc.terminate()
        try:
            self.proc.wait(10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


def wait_state(srv: Served, cond, what: str) -> dict:
    end = time.monotonic() + WAIT_MS / 1000
    while time.monotonic() < end:
        st = srv.state()
        if st["frame"] is not None and cond(st):
            return st
        time.sleep(0.1)
    pytest.fail(f"timed out waiting for {what}; last frame t = {st['frame'] and st['frame']['t']}")


def canvas_pixels(page) -> np.ndarray:
    """The WebGL canvas as an (h, w, 3) uint8 array (its own pixels, no DOM overlay)."""
    from PIL import Image

    url = page.evaluate("document.querySelector('#view canvas').toDataURL('image/png')")
    png = base64.b64decode(url.split(",", 1)[1])
    return np.asarray(Image.open(io.BytesIO(png)).convert("RGB"))


def drawn_fraction(px: np.ndarray) -> float:
    """Share of pixels that differ clearly from the background colour."""
    return float((np.abs(px.astype(int) - BACKGROUND).sum(axis=2) > 40).mean())


def test_live_console(browser, tmp_path: Path) -> None:
    srv = Served(["serve", "police-chase-1"], tmp_path / "serve.log")
    try:
        page = browser.new_page(viewport={"width": 1400, "height": 850})
        page.goto(srv.url)
        page.wait_for_function("window.__console && window.__console.frames > 5", timeout=WAIT_MS)
        assert page.evaluate("window.__console.webgl")
        # the 3-D view draws: drones, cars, grid differ from the background
        assert drawn_fraction(canvas_pixels(page)) > 0.002

        page.get_by_test_id("speed").select_option("5")
        wait_state(srv, lambda s: s["frame"]["speed"] == 5, "speed x5")

        cmd = page.get_by_test_id("command")
        cmd.fill("Track car 2 in a circle.")
        cmd.press("Enter")
        result = page.get_by_test_id("result")
        result.locator(".readback").wait_for(timeout=WAIT_MS)
        assert "circle" in result.locator(".readback").inner_text()
        assert '"formation": "circle"' in result.locator("pre").inner_text()
        row = page.locator("[data-testid=log] .row[data-kind=interpretation]").first
        row.wait_for(timeout=WAIT_MS)
        assert "rules" in row.inner_text() and "ms" in row.inner_text()
        t_cmd = float(row.locator(".t").inner_text())

        def circle_formed(st: dict) -> bool:
            g = st["frame"]["metrics"]["groups"]
            return bool(g) and g[0]["formation"] == "circle" and g[0]["rmse_m"] < 0.5

        st = wait_state(srv, circle_formed, "the circle to form")
        g = st["frame"]["metrics"]["groups"][0]
        assert g["targets"] == ["car2"] and g["size"] == 24
        assert st["frame"]["metrics"]["t"] - t_cmd < 20.0  # sim seconds, not wall time
        # the circle is round: every drone at about the same distance from its centroid
        p = np.asarray(st["frame"]["drones"]).reshape(-1, 3)[:, :2]
        radii = np.linalg.norm(p - p.mean(axis=0), axis=1)
        assert radii.std() < 0.1 * radii.mean()

        # a bad command: the error with the words at fault, nothing applied
        cmd.fill("Track car 9 in a circle.")
        cmd.press("Enter")
        page.wait_for_selector("[data-testid=result][data-state=error]", timeout=WAIT_MS)
        assert "car 9" in result.locator(".error").inner_text()
        assert result.locator("mark").inner_text() == "car 9"
        rej = page.locator("[data-testid=log] .row[data-kind=command_rejected]").first
        rej.wait_for(timeout=WAIT_MS)

        # confirm mode: read back first, applied only on "execute"
        page.get_by_test_id("confirm-mode").check()
        cmd.fill("Track car 2 in a line.")
        cmd.press("Enter")
        page.wait_for_selector("[data-testid=result][data-state=confirm]", timeout=WAIT_MS)
        assert "line" in result.locator(".readback").inner_text()
        assert srv.state()["frame"]["metrics"]["groups"][0]["formation"] == "circle"
        page.get_by_test_id("cancel").click()
        page.wait_for_selector("[data-testid=result]:has-text('cancelled')", timeout=WAIT_MS)
        cmd.fill("Track car 2 in a circle at 3 m spacing.")
        cmd.press("Enter")
        page.get_by_test_id("confirm").click()
        page.wait_for_selector("[data-testid=result][data-state=ok]", timeout=WAIT_MS)
        page.get_by_test_id("confirm-mode").uncheck()

        # the log filter
        page.get_by_test_id("log-category").select_option("interpretation")
        kinds = page.locator("[data-testid=log] .row").evaluate_all(
            "rows => rows.map(r => r.dataset.kind)"
        )
        assert kinds and set(kinds) <= {"interpretation", "command_rejected"}
        page.get_by_test_id("log-category").select_option("")

        # pause: sim time holds; resume: it moves on
        page.get_by_test_id("pause").click()
        page.wait_for_selector("[data-testid=status]:has-text('paused')", timeout=WAIT_MS)
        t_paused = wait_state(srv, lambda s: s["frame"]["paused"], "paused")["frame"]["t"]
        page.wait_for_timeout(600)
        assert srv.state()["frame"]["t"] == t_paused
        page.get_by_test_id("pause").click()
        wait_state(srv, lambda s: s["frame"]["t"] > t_paused + 0.5, "sim time after resume")

        page.wait_for_timeout(500)
        assert drawn_fraction(canvas_pixels(page)) > 0.002
        shot = tmp_path / "console.png"
        page.screenshot(path=str(shot))
        assert shot.stat().st_size > 10_000
        if os.environ.get("UAVGENT_CONSOLE_SCREENSHOT"):
            shutil.copy(shot, os.environ["UAVGENT_CONSOLE_SCREENSHOT"])
        assert page.evaluate("window.__console.errors") == []
        page.close()
    finally:
        srv.stop()


def test_replay_console(browser, tmp_path: Path) -> None:
    run = short_run(tmp_path)
    events = [json.loads(x) for x in (run / "events.jsonl").read_text().splitlines()]
    srv = Served(["replay", str(run), "--paused"], tmp_path / "replay.log")
    try:
        page = browser.new_page(viewport={"width": 1400, "height": 850})
        page.goto(srv.url)
        page.wait_for_function("window.__console && window.__console.frames > 3", timeout=WAIT_MS)
        assert page.get_by_test_id("command").is_disabled()
        assert srv.state()["frame"]["t"] == 0.0 and srv.state()["frame"]["paused"]
        page.get_by_test_id("pause").click()  # play ...
        wait_state(srv, lambda s: s["frame"]["t"] > 0.5, "the replay playing")
        page.get_by_test_id("pause").click()  # ... pause, then drive the slider
        wait_state(srv, lambda s: s["frame"]["paused"], "paused")
        page.get_by_test_id("slider").evaluate(
            "s => { s.value = 8; s.dispatchEvent(new Event('input')); "
            "s.dispatchEvent(new Event('change')); }"
        )
        st = wait_state(srv, lambda s: abs(s["frame"]["t"] - 8.0) < 1e-6, "the seek to 8 s")
        page.wait_for_function("window.__console.t === 8", timeout=WAIT_MS)
        assert "t = 8.00 s" in page.get_by_test_id("clock").inner_text()
        # the log shows what had happened by then, and nothing later
        ts = page.locator("[data-testid=log] .row .t").all_inner_texts()
        assert ts and max(map(float, ts)) <= 8.0
        assert len(ts) == sum(e["t"] <= 8.0 + 1e-9 for e in events)
        # the frame is the recorded one
        with np.load(run / "trajectory.npz") as z:
            k = int(np.searchsorted(z["times"], 8.0 + 1e-9) - 1)
            want = np.round(z["drone_positions"][k], 2).ravel()
        np.testing.assert_allclose(st["frame"]["drones"], want, atol=1e-9)
        assert drawn_fraction(canvas_pixels(page)) > 0.002
        page.screenshot(path=str(tmp_path / "replay.png"))
        page.close()
    finally:
        srv.stop()
