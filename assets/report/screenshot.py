"""A PNG of a report page as headless Chromium draws it (the whole page, or its top HEIGHT pixels).

    python3 screenshot.py DIR/report.html OUT.png [--width 1280] [--height 0]

Waits until every chart is drawn and every image has loaded. Needs the Debian packages chromium,
chromium-driver and python3-selenium (exit 1 naming them when they are missing)."""

from __future__ import annotations

import argparse
import base64
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import headless_browser  # noqa: E402

PAGE_READY = """return document.body.getAttribute('data-charts') !== null &&
  Array.from(document.images).every(function (i) { return i.complete; });"""


def wait_until_drawn(driver, timeout_s: float = 60.0) -> bool:
    """True once render.js has drawn every chart and every <img> finished loading (or failed)."""
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        if driver.execute_script(PAGE_READY):
            return True
        time.sleep(0.1)
    return False


def screenshot(page: str, out: str, width: int = 1280, height: int = 0) -> None:
    driver = headless_browser.open_browser(width, 900)
    try:
        driver.get("file://" + os.path.abspath(page))
        if not wait_until_drawn(driver):
            raise RuntimeError(f"{page}: the charts were not drawn within 60 s")
        size = driver.execute_cdp_cmd("Page.getLayoutMetrics", {})["cssContentSize"]
        clip = {"x": 0, "y": 0, "width": width, "height": height or size["height"], "scale": 1}
        shot = driver.execute_cdp_cmd("Page.captureScreenshot",
                                      {"format": "png", "captureBeyondViewport": True, "clip": clip})
        with open(out, "wb") as f:
            f.write(base64.b64decode(shot["data"]))
    finally:
        driver.quit()


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("page")
    parser.add_argument("out")
    parser.add_argument("--width", type=int, default=1280)
    parser.add_argument("--height", type=int, default=0, help="the top HEIGHT pixels (0: the whole page)")
    args = parser.parse_args()
    if not os.path.isfile(args.page):
        print(f"screenshot: {args.page}: no such file", file=sys.stderr)
        return 2
    try:
        screenshot(args.page, args.out, args.width, args.height)
    except headless_browser.NoBrowser as e:
        print(f"screenshot: {e}", file=sys.stderr)
        return 1
    print(args.out)
    return 0


if __name__ == "__main__":
    sys.exit(main())
