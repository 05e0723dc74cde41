"""Median time from a Translate click to the result on the page, paired with a baseline.

Usage: python bench/bench_web_wait.py BASELINE_CHECKOUT [RUNS]

Starts ``plateflow serve`` from the baseline checkout (e.g. /work/main before the long
polling) and from this one, and clicks Translate on a short protocol RUNS times in
Debian's chromium.  The baseline counts until its result turn appears; this checkout
until the review has opened by itself (one step more), so the comparison favours the
baseline.
"""

from __future__ import annotations

import os
import socket
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx
from playwright.sync_api import sync_playwright

TEXT = ("Quick colour check\n1. Add 100 µL of TMB substrate to each well.\n"
        "2. Incubate for 15 minutes at room temperature.\n3. Read the absorbance at 650 nm.\n")
HERE = Path(__file__).resolve().parents[1]


def serve(root: str) -> tuple[subprocess.Popen, str]:
    with socket.socket() as sock:
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    home = tempfile.mkdtemp()
    env = {**os.environ, "PYTHONPATH": root, "PLATEFLOW_HOME": home}
    process = subprocess.Popen(
        [sys.executable, "-c", "from plateflow.cli.main import app; app()", "serve",
         "--port", str(port), "--store", home + "/runs.sqlite"],
        cwd=root, env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    url = f"http://127.0.0.1:{port}"
    for _ in range(150):
        try:
            if httpx.get(url + "/api/options", timeout=1).status_code == 200:
                break
        except httpx.HTTPError:
            pass
        time.sleep(0.2)
    return process, url


def measure(browser, root: str, review_opens: bool, runs: int) -> list[float]:
    process, url = serve(root)
    page = browser.new_context(viewport={"width": 1280, "height": 800},
                               bypass_csp=True).new_page()
    page.goto(url + "/")
    page.wait_for_selector("body[data-ready=true]")
    times = []
    for i in range(runs):
        page.click("#tab-protocol")
        page.fill("#protocol-text", TEXT + f"\n{i}")
        turns = page.locator("#thread .turn.final").count()
        start = time.perf_counter()
        page.click("#translate")
        page.wait_for_function(
            f"document.querySelectorAll('#thread .turn.final').length > {turns}", polling=10)
        if review_opens:
            page.wait_for_selector("#view-review.active #verdict [data-outcome]")
        times.append(time.perf_counter() - start)
    process.terminate()
    process.wait()
    return times


def main() -> None:
    baseline = sys.argv[1]
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 7
    with sync_playwright() as playwright:
        browser = playwright.chromium.launch(executable_path="/usr/bin/chromium",
                                             headless=True, args=["--no-sandbox"])
        for label, root, opens in (("baseline", baseline, False), ("this", str(HERE), True)):
            times = measure(browser, root, opens, runs)
            print(f"{label:8s} median {statistics.median(times) * 1000:.0f} ms over {runs} "
                  f"(min {min(times) * 1000:.0f}, max {max(times) * 1000:.0f})")
        browser.close()


if __name__ == "__main__":
    main()
