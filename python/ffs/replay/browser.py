"""Headless Chromium for replay pages: the film strip, and the sessions of the browser tests.

Playwright for Python drives the system's Chromium (Debian's `chromium`, installed by
scripts/setup.sh; FFS_CHROMIUM names another binary): Playwright cannot download a browser here.
As root Chromium needs --no-sandbox; WebGL is drawn in software by SwiftShader. Every request
other than the page's own file is refused, and the context is offline."""

from __future__ import annotations

import base64
import contextlib
import os
import pathlib
import shutil

SIZE = (1280, 800)
ARGS = ["--no-sandbox", "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist",
        "--disable-dev-shm-usage"]


class Unavailable(RuntimeError):
    """No headless Chromium here (the message says why)."""


def executable() -> str:
    for name in (os.environ.get("FFS_CHROMIUM"), "chromium", "chromium-browser"):
        if name and (found := shutil.which(name)):
            return found
    raise Unavailable("no Chromium found (Debian's package chromium, which scripts/setup.sh installs; or FFS_CHROMIUM)")


@contextlib.contextmanager
def session():
    """A headless Chromium (one process for every page opened in it)."""
    exe = executable()
    try:
        from playwright.sync_api import sync_playwright
    except ImportError as e:
        raise Unavailable(f"Playwright for Python is not installed ({e}): run scripts/setup.sh") from None
    with sync_playwright() as p:
        try:
            b = p.chromium.launch(executable_path=exe, headless=True, args=ARGS)
        except Exception as e:  # noqa: BLE001  (a browser that does not start: the reason is in e)
            raise Unavailable(f"{exe} does not start headless: {str(e).splitlines()[0]}") from None
        try:
            yield b
        finally:
            b.close()


class Page:
    """A replay page opened in `browser` at `size`, offline: console errors and refused
    requests are collected in `errors`."""

    def __init__(self, browser, html, size=SIZE):
        self.url = pathlib.Path(html).resolve().as_uri()
        self.context = browser.new_context(viewport={"width": size[0], "height": size[1]}, device_scale_factor=1)
        self.context.set_offline(True)
        self.errors = []
        self.page = self.context.new_page()
        self.page.on("console", lambda m: m.type == "error" and self.errors.append(m.text))
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))

        def route(r):
            if r.request.url.split("#")[0] == self.url:
                r.continue_()
            else:
                self.errors.append(f"request refused: {r.request.url}")
                r.abort()

        self.context.route("**/*", route)

    def open(self, t=None):
        """Loads the page (at #t=T if given) and waits until its viewer is ready."""
        self.page.goto(self.url + (f"#t={t!r}" if t is not None else ""), wait_until="load")
        self.page.wait_for_function("window.replay && window.replay.ready", timeout=60_000)
        return self

    def at(self, t):
        """Shows time t as the fragment does (paused); returns the sample shown."""
        self.page.evaluate("t => { location.hash = 't=' + t; }", t)
        self.page.wait_for_function("t => window.replay.times[window.replay.sampleAt(t)] <= t + 1e-9 && "
                                    "location.hash === '#t=' + t", arg=t)
        return self.page.evaluate("t => window.replay.setTime(t)", t)

    def js(self, expression, arg=None):
        return self.page.evaluate(expression, arg)

    def screenshot(self) -> bytes:
        return self.page.locator("#view").screenshot()

    def close(self):
        self.context.close()


def film_strip(html, png, frames=6, size=(400, 300), browser=None):
    """Draws `frames` frames across the run of page `html` with the page itself and writes them
    side by side to `png`. Raises Unavailable without Chromium."""
    with (contextlib.nullcontext(browser) if browser else session()) as b:
        p = Page(b, html).open(t=0.0)
        try:
            url = p.js("([n, w, h]) => window.replay.filmStrip(n, w, h)", [frames, size[0], size[1]])
            if p.errors:
                raise RuntimeError(f"{html}: the page reported errors: {p.errors[:3]}")
        finally:
            p.close()
    pathlib.Path(png).write_bytes(base64.b64decode(url.split(",", 1)[1]))
    return png
