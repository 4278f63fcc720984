#!/usr/bin/python3
"""Drives a report's linked player (core/report_page.h) in headless Chromium as a user would, over
the DevTools protocol (--remote-debugging-pipe), and checks what the page draws.

  report_drive.py PAGE.html --shots DIR [--prefix NAME] [--min-time-charts N] [--videos N]

Checks, reading the drawn SVG (axis labels and the red cursor rule) and the videos' currentTime:
- seeking (the arrow keys, a frame at a time, and setting a video's time as its own controls
  would) moves the cursor of every time chart to the instant of the frame shown, within 1 px
  and within half a frame;
- with several videos, every video shows its own frame of the same instant (half a frame);
- a click on a plot seeks every video to the instant under the pointer (within 1.5 px), a drag
  follows the pointer;
- space plays (the time advances and the cursor follows), space again pauses;
- the speed chooser sets the playing rate (1/16 of real time: playbackRate 1/16 x fps/playback fps);
- the test status element is hidden (no test text on the page a coach sees).
Screenshots (PNG) of the player at the take-off and of the plots go to --shots.
Prints the cursor's largest error (px and ms) and the click's error; exit 1 on any failure.
"""
import argparse
import base64
import fcntl
import json
import os
import shutil
import subprocess
import sys
import tempfile
import time


class Chromium:
    """A headless Chromium with one page, spoken to over the DevTools pipe (fd 3 in, fd 4 out)."""

    def __init__(self, work, width, height):
        to_child_r, self.to_child = os.pipe()
        self.from_child, from_child_w = os.pipe()
        # Out of the way of 3 and 4 before the child moves them there (and keeps only those).
        low = (to_child_r, from_child_w)
        to_child_r, from_child_w = fcntl.fcntl(to_child_r, fcntl.F_DUPFD, 10), fcntl.fcntl(from_child_w, fcntl.F_DUPFD, 10)
        for fd in low:
            os.close(fd)

        def fds():
            os.dup2(to_child_r, 3)
            os.dup2(from_child_w, 4)

        self.proc = subprocess.Popen(
            ["chromium", "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync",
             "--host-resolver-rules=MAP * ~NOTFOUND", "--remote-debugging-pipe", f"--user-data-dir={work}",
             f"--window-size={width},{height}", "--autoplay-policy=no-user-gesture-required", "about:blank"],
            preexec_fn=fds, pass_fds=(3, 4), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(to_child_r)
        os.close(from_child_w)
        self.buffer, self.next_id, self.session = b"", 0, None
        targets = self.call("Target.getTargets")["targetInfos"]
        page = next(t for t in targets if t["type"] == "page")
        self.session = self.call("Target.attachToTarget", targetId=page["targetId"], flatten=True)["sessionId"]
        self.call("Page.enable")
        self.call("Runtime.enable")

    def call(self, method, **params):
        self.next_id += 1
        message = {"id": self.next_id, "method": method, "params": params}
        if self.session and not method.startswith("Target."):
            message["sessionId"] = self.session
        os.write(self.to_child, json.dumps(message).encode() + b"\0")
        while True:
            while b"\0" not in self.buffer:
                chunk = os.read(self.from_child, 1 << 20)
                if not chunk:
                    raise RuntimeError("Chromium closed the DevTools pipe")
                self.buffer += chunk
            raw, self.buffer = self.buffer.split(b"\0", 1)
            reply = json.loads(raw)
            if reply.get("id") == self.next_id:
                if "error" in reply:
                    raise RuntimeError(f"{method}: {reply['error']}")
                return reply.get("result", {})

    def js(self, expression):
        result = self.call("Runtime.evaluate", expression=expression, awaitPromise=True, returnByValue=True)
        if "exceptionDetails" in result:
            raise RuntimeError(f"page script failed: {result['exceptionDetails'].get('exception', {}).get('description')}")
        return result["result"].get("value")

    def key(self, key, code, keycode):
        for kind in ("keyDown", "keyUp"):
            self.call("Input.dispatchKeyEvent", type=kind, key=key, code=code, windowsVirtualKeyCode=keycode)

    def mouse(self, kind, x, y, buttons=1):
        self.call("Input.dispatchMouseEvent", type=kind, x=x, y=y, button="left", buttons=buttons, clickCount=1)

    def screenshot(self, path, clip=None):
        params = {"format": "png"}
        if clip:
            params.update(clip=dict(clip, scale=1), captureBeyondViewport=True)
        open(path, "wb").write(base64.b64decode(self.call("Page.captureScreenshot", **params)["data"]))

    def close(self):
        try:
            self.call("Browser.close")
        except Exception:
            pass
        try:
            self.proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            self.proc.kill()


# The page state the checks read: every video's time and timeline, and for every time chart the
# x axis (pixel = a + b t from its labels) and the cursor's pixel.
STATE_JS = r"""(() => {
  const videos = skjumpVideos.map(v => Object.assign({t: document.getElementById(v.id).currentTime, frame_s: 1 / v.fps,
      paused: document.getElementById(v.id).paused, seeking: document.getElementById(v.id).seeking, rate: document.getElementById(v.id).playbackRate}, v));
  const charts = [];
  for (const chart of skjumpCharts.filter(c => c.linked)) {
    const root = document.getElementById(chart.id);
    const axis = [...root.querySelectorAll('g.role-axis')].find(g => (g.getAttribute('aria-label') || '').startsWith('X-axis'));
    const ticks = axis ? [...axis.querySelectorAll('g.role-axis-label text')].map(t => {
      const r = t.getBoundingClientRect();
      return [Number(t.textContent.replace('\u2212', '-')), r.left + r.width / 2 + window.scrollX];
    }) : [];
    const line = root.querySelector('g.cursor_marks line');
    const r = line ? line.getBoundingClientRect() : null;
    const plot = root.querySelector('path.background');
    const p = plot ? plot.getBoundingClientRect() : null;
    charts.push({id: chart.id, ticks, cursor: r ? r.left + r.width / 2 + window.scrollX : null,
                 plot: p ? [p.left + window.scrollX, p.top + window.scrollY, p.width, p.height] : null});
  }
  return {videos, charts, status: document.getElementById('skjump-status').textContent,
          status_hidden: document.getElementById('skjump-status').hidden, readout: (document.getElementById('skjump-time') || {}).textContent};
})()"""


def axis_fit(ticks):
    """(a, b) of pixel = a + b t from the labelled ticks (least squares)."""
    n = len(ticks)
    mt = sum(t for t, _ in ticks) / n
    mx = sum(x for _, x in ticks) / n
    b = sum((t - mt) * (x - mx) for t, x in ticks) / sum((t - mt) ** 2 for t, _ in ticks)
    return mx - b * mt, b


def shown_instant(video):
    """The instant (page time axis) of the frame a video shows."""
    n = max(0, min(video["frames"] - 1, int(video["t"] * video["playback_fps"] + 1e-4)))
    return video["frame0"] + n / video["fps"], n


def wait_for(browser, condition, what, timeout=60):
    end, state = time.time() + timeout, None
    while time.time() < end:
        try:
            state = browser.js(STATE_JS)
        except RuntimeError as e:  # the page still loading
            state = str(e)
        if isinstance(state, dict) and condition(state):
            return state
        time.sleep(0.1)
    raise AssertionError(f"timed out waiting for {what}: {json.dumps(state)[:400]}")


def settled(state):
    """Every cursor at the lead video's instant and every other video at its frame of that instant."""
    lead_t, _ = shown_instant(state["videos"][0])
    if any(v["seeking"] for v in state["videos"]):
        return False
    if sync_errors(state, lead_t) > state["videos"][0]["frame_s"] / 2 + 1e-9:
        return False
    for chart in state["charts"]:
        if chart["cursor"] is None or len(chart["ticks"]) < 2:
            return False
        a, b = axis_fit(chart["ticks"])
        if abs(a + b * lead_t - chart["cursor"]) > 1.0:
            return False
    return True


def cursor_errors(state):
    """Largest distance (px, and s) of each time chart's cursor from the lead video's instant."""
    lead_t, _ = shown_instant(state["videos"][0])
    worst_px, worst_s = 0.0, 0.0
    for chart in state["charts"]:
        a, b = axis_fit(chart["ticks"])
        error_px = abs(a + b * lead_t - chart["cursor"])
        worst_px, worst_s = max(worst_px, error_px), max(worst_s, error_px / abs(b))
    return worst_px, worst_s


def sync_errors(state, instant):
    """Largest distance (s) of each video's shown frame from `instant` (for those whose clip holds it)."""
    worst = 0.0
    for v in state["videos"]:
        n = round((instant - v["frame0"]) * v["fps"])
        if 0 <= n < v["frames"]:
            t, _ = shown_instant(v)
            worst = max(worst, abs(t - instant))
    return worst


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("page")
    ap.add_argument("--shots", required=True)
    ap.add_argument("--prefix", default="report")
    ap.add_argument("--min-time-charts", type=int, default=1)
    ap.add_argument("--videos", type=int, default=1)
    args = ap.parse_args()
    os.makedirs(args.shots, exist_ok=True)
    work = tempfile.mkdtemp()
    fails = []
    browser = Chromium(work, 1300, 1000)
    try:
        browser.call("Page.navigate", url="file://" + os.path.abspath(args.page))
        state = wait_for(browser, lambda s: s["status"].startswith("charts rendered") and "video loaded" in s["status"]
                         and s["status"].split()[2].split("/")[0] == s["status"].split()[2].split("/")[1].rstrip(";"),
                         "every chart and the video")
        print(f"  player: {state['status']}; {len(state['charts'])} time charts, {len(state['videos'])} videos")
        if not state["status_hidden"]:
            fails.append("the test status line is visible")
        if len(state["charts"]) < args.min_time_charts:
            fails.append(f"{len(state['charts'])} time charts < {args.min_time_charts}")
        if len(state["videos"]) != args.videos:
            fails.append(f"{len(state['videos'])} linked videos, expected {args.videos}")
        lead = state["videos"][0]
        fps = lead["fps"]
        frame_s = 1 / fps

        # Seeking: the lead video set to frames as its own controls would, then the arrow keys.
        worst_px = worst_s = worst_sync = 0.0
        takeoff_frame = round(-lead["frame0"] * fps)
        for n in (5, takeoff_frame, lead["frames"] - 6):
            browser.js(f"document.getElementById('{lead['id']}').currentTime = {(n + 0.5) / lead['playback_fps']}")
            state = wait_for(browser, lambda s, n=n: shown_instant(s["videos"][0])[1] == n and settled(s), f"frame {n}")
            px, s = cursor_errors(state)
            worst_px, worst_s = max(worst_px, px), max(worst_s, s)
            worst_sync = max(worst_sync, sync_errors(state, shown_instant(state["videos"][0])[0]))
        start = shown_instant(state["videos"][0])[1]
        for _ in range(3):
            browser.key("ArrowLeft", "ArrowLeft", 37)
        state = wait_for(browser, lambda s: shown_instant(s["videos"][0])[1] == start - 3 and settled(s), "three frames back by the arrow key")
        px, s = cursor_errors(state)
        worst_px, worst_s = max(worst_px, px), max(worst_s, s)
        worst_sync = max(worst_sync, sync_errors(state, shown_instant(state["videos"][0])[0]))
        print(f"  seeking moves every cursor: largest error {worst_px:.2f} px ({worst_s * 1000:.2f} ms; a frame is "
              f"{frame_s * 1000:.2f} ms); videos apart by at most {worst_sync * 1000:.2f} ms")
        if worst_px > 1.0 or worst_s > frame_s / 2:
            fails.append(f"a cursor is {worst_px:.2f} px / {worst_s * 1000:.2f} ms off the video's instant")
        if worst_sync > frame_s / 2 + 1e-9:
            fails.append(f"the videos show instants {worst_sync * 1000:.2f} ms apart")
        if "from the take-off" not in (state["readout"] or ""):
            fails.append(f"the time readout reads {state['readout']!r}")

        # At the take-off: a screenshot of the video with its controls and the first plots.
        browser.js(f"document.getElementById('{lead['id']}').currentTime = {(takeoff_frame + 0.5) / lead['playback_fps']}")
        state = wait_for(browser, lambda s: shown_instant(s["videos"][0])[1] == takeoff_frame and settled(s), "the take-off frame")
        top = browser.js(f"document.getElementById('{lead['id']}').getBoundingClientRect().top + window.scrollY")
        browser.screenshot(os.path.join(args.shots, f"{args.prefix}_player.png"), {"x": 0, "y": max(0, top - 60), "width": 1300, "height": 1500})

        # A click on a plot at a known instant, then a drag.
        chart = state["charts"][0]
        a, b = axis_fit(chart["ticks"])
        left, top, width, height = chart["plot"]
        x0, x1 = (left + 1 - a) / b, (left + width - 1 - a) / b
        worst_click = 0.0
        for frac in (0.3, 0.75):
            target = x0 + frac * (x1 - x0)
            browser.js(f"window.scrollTo(0, {top - 300})")
            scroll = browser.js("window.scrollY")
            x, y = a + b * target, top + height / 2 - scroll
            browser.mouse("mousePressed", x, y)
            browser.mouse("mouseReleased", x, y, 0)
            state = wait_for(browser, lambda s: abs(shown_instant(s["videos"][0])[0] - target) <= frame_s / 2 + 1.5 / abs(b)
                             and settled(s), f"the click at t = {target:.3f} s")
            error = abs(shown_instant(state["videos"][0])[0] - target)
            worst_click = max(worst_click, error)
            if not state["videos"][0]["paused"]:
                fails.append("a click on a plot left the video playing")
            worst_sync = max(worst_sync, sync_errors(state, shown_instant(state["videos"][0])[0]))
        drag_from, drag_to = x0 + 0.2 * (x1 - x0), x0 + 0.6 * (x1 - x0)
        browser.mouse("mousePressed", a + b * drag_from, y)
        for k in range(1, 6):
            browser.mouse("mouseMoved", a + b * (drag_from + (drag_to - drag_from) * k / 5), y)
        browser.mouse("mouseReleased", a + b * drag_to, y, 0)
        state = wait_for(browser, lambda s: abs(shown_instant(s["videos"][0])[0] - drag_to) <= frame_s / 2 + 1.5 / abs(b)
                         and settled(s), "the end of the drag")
        print(f"  a click on {chart['id']} seeks the video: largest error {worst_click * 1000:.2f} ms "
              f"(half a frame and 1.5 px allowed: {(frame_s / 2 + 1.5 / abs(b)) * 1000:.2f} ms); a drag followed")
        browser.screenshot(os.path.join(args.shots, f"{args.prefix}_plots.png"),
                           {"x": 0, "y": max(0, top - 120), "width": 1300, "height": 1000})

        # Space plays at the chosen speed and the cursor follows; space pauses.
        browser.js("(() => { const s = document.getElementById('skjump-speed'); s.value = '0.0625';"
                   " s.dispatchEvent(new Event('change')); })()")
        before = shown_instant(state["videos"][0])[0]
        browser.js(f"document.getElementById('{lead['id']}').currentTime = {(5 + 0.5) / lead['playback_fps']}")
        wait_for(browser, lambda s: shown_instant(s["videos"][0])[1] == 5 and settled(s), "frame 5")
        browser.key(" ", "Space", 32)
        time.sleep(1.0)
        playing = browser.js(STATE_JS)
        browser.key(" ", "Space", 32)
        state = wait_for(browser, lambda s: s["videos"][0]["paused"] and settled(s), "the pause")
        advanced = shown_instant(state["videos"][0])[1] - 5
        want_rate = 0.0625 * lead["fps"] / lead["playback_fps"]
        print(f"  space played {advanced} frames in about 1 s at 1/16 speed (playbackRate {playing['videos'][0]['rate']:.4f}); "
              f"space paused; the cursor followed")
        if playing["videos"][0]["paused"] or advanced < 2:
            fails.append(f"space did not play the video ({advanced} frames on)")
        if abs(playing["videos"][0]["rate"] - want_rate) > 1e-6:
            fails.append(f"playbackRate {playing['videos'][0]['rate']} at 1/16 speed, expected {want_rate}")
        if advanced > 0.0625 * lead["fps"] * 3 + 3:
            fails.append(f"{advanced} frames in about 1 s is faster than 1/16 of real time")
        del before
    except (AssertionError, RuntimeError, StopIteration) as e:
        fails.append(str(e))
    finally:
        browser.close()
        shutil.rmtree(work, ignore_errors=True)
    if fails:
        print("FAILED:", "; ".join(fails))
        return 1
    print(f"  screenshots: {args.shots}/{args.prefix}_player.png, {args.prefix}_plots.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
