"""The spectator page in headless Chromium: the scene renders (the pitch's green), the
scoreboard shows the log's score, and seeking the timeline changes the time shown."""
from __future__ import annotations

import os
import time
from pathlib import Path

import numpy as np
import pytest

from match.recording.sample import record_sample_match
from match.spectator.app import SpectatorParams
from match.spectator.replay import ReplaySpectator
from polling import free_port

CHROMIUM = "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--enable-unsafe-swiftshader", "--use-angle=swiftshader", "--disable-gpu"]
SHOTS = Path(os.environ.get("SPL_SHOTS", "")) if os.environ.get("SPL_SHOTS") else None


def green_fraction(png: bytes) -> float:
    """Fraction of pixels that are pitch green (green clearly above red and blue)."""
    from io import BytesIO

    from PIL import Image
    rgb = np.asarray(Image.open(BytesIO(png)).convert("RGB")).astype(int)
    r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
    return float(np.mean((g > r + 40) & (g > b + 40)))


def distinct_colours(png: bytes) -> int:
    from io import BytesIO

    from PIL import Image
    rgb = np.asarray(Image.open(BytesIO(png)).convert("RGB"))
    return len(np.unique(rgb.reshape(-1, 3) // 16, axis=0))


@pytest.mark.browser
def test_spectator_page_renders_scores_and_seeks(tmp_path):
    from playwright.sync_api import sync_playwright
    log = tmp_path / "match.mcap"
    record_sample_match(log)
    spectator = ReplaySpectator(log, SpectatorParams(port=free_port()), start_paused=True).start()
    try:
        with sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, headless=True, args=ARGS)
            page = browser.new_page(viewport={"width": 1280, "height": 720})
            page.goto(spectator.url)
            page.wait_for_selector("canvas", timeout=120000)
            page.wait_for_selector("#spl-score", timeout=120000)
            assert page.locator("#spl-score").inner_text().strip() == "0 : 0"
            assert "sim time 0.0 s" in page.locator("#spl-simtime").inner_text()
            canvas = page.locator("canvas").first
            deadline = time.monotonic() + 120.0   # software WebGL takes a while for a frame (longer on a loaded machine)
            while True:
                shot = canvas.screenshot()
                if green_fraction(shot) > 0.2 or time.monotonic() > deadline:
                    break
                time.sleep(0.3)
            if SHOTS:
                (SHOTS / "spectator_start.png").write_bytes(shot)
            assert distinct_colours(shot) > 10          # not blank
            assert green_fraction(shot) > 0.2           # the pitch fills much of the view

            # seek with the timeline slider, as a user would: focus its thumb, press End
            thumb = page.locator("[role=slider]").first
            thumb.focus()
            page.keyboard.press("End")
            page.wait_for_function(
                "document.querySelector('#spl-simtime') && "
                "!document.querySelector('#spl-simtime').innerText.includes('sim time 0.0 s')",
                timeout=60000)
            simtime = page.locator("#spl-simtime").inner_text()
            assert f"sim time {spectator.timeline.end:.1f} s" in simtime
            assert page.locator("#spl-score").inner_text().strip() == "2 : 1"
            assert spectator.time == pytest.approx(spectator.timeline.end)
            # seek back to the middle with the keyboard: time shown changes again
            page.keyboard.press("Home")
            page.wait_for_function(
                "document.querySelector('#spl-simtime').innerText.includes('sim time 0.0 s')",
                timeout=60000)
            assert page.locator("#spl-score").inner_text().strip() == "0 : 0"
            if SHOTS:
                (SHOTS / "spectator_page.png").write_bytes(page.screenshot())
            browser.close()
    finally:
        spectator.stop()
