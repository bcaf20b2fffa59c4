"""Console frame rate and page weight in headless Chromium (decision 024).

Starts ``uavgent serve`` on a copy of police-chase-1 with ``--drones N`` drones (the grid
command of its timeline, as fast as real time allows), loads the page in Debian's chromium
(Playwright, software WebGL: no GPU), and reports the browser's render rate (frames per
second of ``requestAnimationFrame``), the rate at which state frames arrive, the bytes the page
loaded and the server's CPU share.  Numbers depend on the machine's load; compare rows
measured together.

    .venv/bin/python benchmarks/console_fps.py --drones 24 --drones 1000
    .venv/bin/python benchmarks/console_fps.py --url http://127.0.0.1:8080/ --fps-js window.__fps
"""

from __future__ import annotations

import argparse
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

CHROMIUM = "/usr/bin/chromium"
FLAGS = [
    "--headless",
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]
SCENARIO = Path(__file__).parents[1] / "uavgent" / "scenarios" / "police-chase-1.toml"


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def scenario_with(n: int, folder: Path) -> Path:
    """police-chase-1 with ``n`` drones (spread grown with the swarm), first command only."""
    text = SCENARIO.read_text().split("[[commands]]")
    body = text[0].replace("count = 24", f"count = {n}")
    body = body.replace("spread = 14.0", f"spread = {14.0 * max(1.0, (n / 24) ** 0.5):.1f}")
    path = folder / f"police-chase-{n}.toml"
    path.write_text(body + "[[commands]]" + text[1])
    return path


def cpu_seconds(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def measure(url: str, fps_js: str, frames_js: str | None, pid: int | None, seconds: int) -> dict:
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS)
        page = b.new_page(viewport={"width": 1400, "height": 850})
        sizes: list[int] = []
        cdp = page.context.new_cdp_session(page)
        cdp.send("Network.enable")
        cdp.on("Network.loadingFinished", lambda e: sizes.append(e["encodedDataLength"]))
        page.goto(url)
        time.sleep(4)
        fps, frames = [], []
        f0 = page.evaluate(frames_js) if frames_js else 0
        c0, w0 = (cpu_seconds(pid) if pid else 0.0), time.monotonic()
        for _ in range(seconds):
            time.sleep(1)
            fps.append(page.evaluate(fps_js))
        wall = time.monotonic() - w0
        out = {
            "fps_median": statistics.median(fps),
            "fps_samples": fps,
            "page_kib": round(sum(sizes) / 1024, 1),
            "js_ms_per_draw": page.evaluate("window.__console && window.__console.drawMs"),
            "js_ms_per_state_frame": page.evaluate("window.__console && window.__console.frameMs"),
        }
        if frames_js:
            out["state_frames_per_s"] = round((page.evaluate(frames_js) - f0) / wall, 1)
            frames.append(out["state_frames_per_s"])
        if pid:
            out["server_cpu_share"] = round((cpu_seconds(pid) - c0) / wall, 2)
        b.close()
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--drones", type=int, action="append", help="swarm sizes (repeatable)")
    ap.add_argument("--url", help="measure this page instead (e.g. a NiceGUI prototype)")
    ap.add_argument("--fps-js", default="window.__console.fps")
    ap.add_argument("--pid", type=int, help="with --url: the server's pid, for its CPU share")
    ap.add_argument("--seconds", type=int, default=8)
    ap.add_argument("--paused", action="store_true", help="serve paused: the page's cost only")
    args = ap.parse_args()
    if args.url:
        print(
            json.dumps(
                {"url": args.url, **measure(args.url, args.fps_js, None, args.pid, args.seconds)}
            )
        )
        return
    load = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as tmp:
        for n in args.drones or [24, 1000]:
            port = free_port()
            toml = scenario_with(n, Path(tmp))
            exe = [sys.executable, "-m", "uavgent.cli", "serve", str(toml), "--timeline"]
            exe += ["--paused"] if args.paused else []
            proc = subprocess.Popen(
                [*exe, "--port", str(port), "--no-browser"],
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
            )
            try:
                url = f"http://127.0.0.1:{port}/"
                for _ in range(600):
                    try:
                        urllib.request.urlopen(url + "api/state", timeout=1)
                        break
                    except OSError:
                        time.sleep(0.1)
                row = measure(url, args.fps_js, "window.__console.frames", proc.pid, args.seconds)
                print(
                    json.dumps(
                        {"drones": n, "paused": args.paused, "load_avg_1min": round(load, 2), **row}
                    )
                )
            finally:
                proc.terminate()
                proc.wait(10)


if __name__ == "__main__":
    main()
