"""Debian's Chromium, headless, through Selenium and chromium-driver: the browser the report's page check and
its screenshot use. The browser console and the network events are logged (goog:loggingPrefs) so a
caller can read console errors and failed requests after a page has loaded."""

from __future__ import annotations

import os
import shutil
from typing import Any, Optional

CHROMIUM = os.environ.get("VSGRASP_CHROMIUM", "/usr/bin/chromium")
CHROMEDRIVER = os.environ.get("VSGRASP_CHROMEDRIVER", "/usr/bin/chromedriver")
PACKAGES = "chromium chromium-driver python3-selenium"


class NoBrowser(Exception):
    """Chromium, its driver or Selenium is not installed; the message names the Debian packages."""


def missing_browser() -> Optional[str]:
    """Why no headless browser can start here (a sentence naming what to install), or None."""
    try:
        import selenium  # noqa: F401
    except ImportError:
        return f"the Python module selenium is missing: apt-get install {PACKAGES}"
    for program in (CHROMIUM, CHROMEDRIVER):
        if not (os.path.isfile(program) and os.access(program, os.X_OK)) and not shutil.which(program):
            return f"{program} is missing: apt-get install {PACKAGES}"
    return None


def open_browser(width: int = 1280, height: int = 900) -> Any:
    """A headless Chromium WebDriver with the browser and performance logs on; the caller quits it."""
    reason = missing_browser()
    if reason:
        raise NoBrowser(reason)
    from selenium import webdriver
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = CHROMIUM
    for flag in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                 "--hide-scrollbars", "--mute-audio", "--no-first-run", "--disable-extensions",
                 "--disable-background-networking", "--disable-component-update",
                 f"--window-size={width},{height}"):
        options.add_argument(flag)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL", "performance": "ALL"})
    return webdriver.Chrome(service=Service(executable_path=CHROMEDRIVER), options=options)
