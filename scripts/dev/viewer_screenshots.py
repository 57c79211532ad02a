"""The docs' viewer screenshots: the three paper configurations' 120 s walks overlaid, one picture
per tab, taken from a headless Rerun viewer (Mesa's software Vulkan driver will do).

    .venv/bin/python scripts/dev/viewer_screenshots.py [--ecowalker target/release/ecowalker] [--out docs/img]

Each tab is sent to the viewer with `ecowalker view --rerun URL --tab TAB --views-only` (the viewer's
panels hidden, and with them the top bar's notices of a software renderer), and the picture is taken
through Rerun's viewer client once the viewer's start-up notifications have gone (they cover the
views in `rerun --screenshot-to`'s pictures, which are taken at once).
"""

import argparse
import os
import signal
import subprocess
import tempfile
import time

from rerun.experimental import ViewerClient

TABS = {"Gait cycle": "viewer-gait-cycle.png", "Ankle power": "viewer-ankle-power.png", "Robot": "viewer-robot.png"}
CONFIGS = ["gas-sol", "sol", "gas"]


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--ecowalker", default="target/release/ecowalker")
    ap.add_argument("--rerun", default=".venv/bin/rerun")
    ap.add_argument("--out", default="docs/img")
    ap.add_argument("--port", type=int, default=9891)
    ap.add_argument("--settle-s", type=float, default=20.0, help="wait after sending a tab, s")
    a = ap.parse_args()
    exe = os.path.abspath(a.ecowalker)
    with tempfile.TemporaryDirectory() as d:
        runs = []
        for c in CONFIGS:
            out = os.path.join(d, f"{c}.csv")
            print(f"walking {c} (120 s)", flush=True)
            subprocess.run([exe, "simulate", "--config", c, "--out", out], check=True, stdout=subprocess.DEVNULL)
            runs.append(out)
        for k, (tab, name) in enumerate(TABS.items()):
            # A fresh viewer per tab, on a port of its own, in a process group of its own (the
            # `rerun` wrapper starts the viewer as a child; the group takes both down).
            port = a.port + k
            url = f"rerun+http://127.0.0.1:{port}/proxy"
            viewer = subprocess.Popen(
                [a.rerun, "--headless", "--window-size", "1600x1000", "--port", str(port), "--hide-welcome-screen"],
                stdout=subprocess.DEVNULL,
                stderr=subprocess.DEVNULL,
                start_new_session=True,
            )
            try:
                time.sleep(4)
                client = ViewerClient.connect(url)
                subprocess.run([exe, "view", *runs, "--rerun", url, "--tab", tab, "--views-only"], check=True)
                time.sleep(a.settle_s)
                path = os.path.abspath(os.path.join(a.out, name))
                client.save_screenshot(path)
                time.sleep(2)
                print(f"{tab}: {path}", flush=True)
            finally:
                os.killpg(viewer.pid, signal.SIGTERM)
                viewer.wait()


if __name__ == "__main__":
    main()
