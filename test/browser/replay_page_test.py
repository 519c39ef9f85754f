#!/usr/bin/python3
"""The replay page in a real browser (ctest -L browser; docs/replay.md "What is tested").

Makes a short run of experiments/manipulation/arm_swing.yaml (the arm swings forward from
t = 3 s), writes its replay folder with `aerowrench replay`, then with headless Chromium:
  1. loads index.html?t=T&paused=1 from file:// and reads the DOM (--dump-dom): the page must
     report data-status="ready", data-errors="0" and the time it was asked for, and Chromium's
     log must hold no console error;
  2. screenshots it at t = 1 s (arm at home) and t = 5.5 s (arm forward) and twice at 1 s: the
     two times must differ in more than MIN_CHANGED of the pixels, the repeat in less than
     MAX_REPEAT_CHANGED, and the robot must cover more than MIN_DRAWN of the picture;
  3. at t = 1 s with collision=1 (the collision shapes instead of the URDF's visual meshes): the
     picture must differ from the visual one in more than MIN_CHANGED of the pixels;
  4. a second folder with --beside (the same scenario without compensation): the page must be
     ready without errors, and each half of its picture must show a robot (more than
     MIN_DRAWN / 2 of the half's pixels).
Exit 77 (skipped) when chromium is absent, unless AEROWRENCH_REQUIRE_BROWSER=1 (.ci/run).
"""
import argparse
import os
import re
import shutil
import subprocess
import sys

import matplotlib.image
import numpy as np

MIN_CHANGED = 0.002        # fraction of pixels that differ between t = 1 s and t = 5.5 s
MAX_REPEAT_CHANGED = 0.0005  # the same time drawn twice
MIN_DRAWN = 0.01           # fraction of pixels that are not background or ground
PIXEL_TOLERANCE = 0.06     # per channel, of 1, for a pixel to count as changed
WINDOW = "900,700"
T_HOME_S, T_FORWARD_S = 1.0, 5.5


def run(command, **kw):
    print("+", " ".join(command), flush=True)
    return subprocess.run(command, check=True, text=True, capture_output=True, **kw)


def chromium_command(chromium, extra, url):
    return [chromium, "--headless=new", "--no-sandbox", "--disable-gpu-sandbox",
            "--use-angle=swiftshader", "--enable-unsafe-swiftshader",
            "--hide-scrollbars", "--window-size=" + WINDOW, "--virtual-time-budget=8000",
            "--enable-logging=stderr", "--v=0", "--user-data-dir=" + extra.pop(0)] + extra + [url]


def page_state(chromium, profile, url):
    out = subprocess.run(chromium_command(chromium, [profile, "--dump-dom"], url), text=True,
                         capture_output=True, timeout=120)
    body = re.search(r"<body([^>]*)>", out.stdout)
    attrs = dict(re.findall(r'(data-[a-z]+)="([^"]*)"', body.group(1))) if body else {}
    status = re.search(r'<pre id="status">(.*?)</pre>', out.stdout, re.S)
    console_errors = [l for l in out.stderr.splitlines()
                      if "CONSOLE" in l and ("Uncaught" in l or ":ERROR:" in l or "error" in l.lower())]
    return attrs, status.group(1) if status else "", console_errors


def screenshot(chromium, profile, url, path):
    subprocess.run(chromium_command(chromium, [profile, "--screenshot=" + path], url),
                   text=True, capture_output=True, timeout=120)
    if not os.path.exists(path):
        sys.exit("FAIL: chromium wrote no screenshot " + path)
    return matplotlib.image.imread(path)[:, :, :3]


def changed_fraction(a, b):
    return float(np.mean(np.any(np.abs(a - b) > PIXEL_TOLERANCE, axis=2)))


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--aerowrench", required=True)
    p.add_argument("--source", required=True)
    p.add_argument("--work", required=True)
    a = p.parse_args()
    chromium = shutil.which("chromium")
    if chromium is None:
        if os.environ.get("AEROWRENCH_REQUIRE_BROWSER") == "1":
            sys.exit("FAIL: chromium not found and AEROWRENCH_REQUIRE_BROWSER=1 "
                     "(scripts/install-deps.sh installs it)")
        print("SKIP: chromium not found (scripts/install-deps.sh installs it)")
        return 77
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    run_dir, replay_dir = os.path.join(a.work, "run"), os.path.join(a.work, "replay")
    run([a.aerowrench, "run", os.path.join(a.source, "experiments/manipulation/arm_swing.yaml"),
         "--out", run_dir, "--set", "duration_s=7"])
    print(run([a.aerowrench, "replay", run_dir, "--out", replay_dir]).stdout)
    index = "file://" + os.path.abspath(os.path.join(replay_dir, "index.html"))
    profile = os.path.join(a.work, "profile")
    failures = []

    attrs, status, console_errors = page_state(chromium, profile, index + "?t=2.5&paused=1")
    print("DOM:", attrs, "status:", status.strip())
    if attrs.get("data-status") != "ready":
        failures.append("the page did not report ready: " + repr(attrs) + " " + status)
    if attrs.get("data-errors") != "0":
        failures.append("the page recorded errors: " + status)
    if abs(float(attrs.get("data-t", "nan")) - 2.5) > 0.011:
        failures.append("the page is at t = %s s, asked for 2.5 s" % attrs.get("data-t"))
    if console_errors:
        failures.append("console errors: " + " | ".join(console_errors))

    shots = {}
    for name, t in (("home", T_HOME_S), ("forward", T_FORWARD_S), ("home_again", T_HOME_S)):
        path = os.path.join(a.work, name + ".png")
        shots[name] = screenshot(chromium, profile, index + "?t=%g&paused=1" % t, path)
    background = shots["home"][5, 5]
    drawn = float(np.mean(np.any(np.abs(shots["home"] - background) > 0.15, axis=2)))
    moved = changed_fraction(shots["home"], shots["forward"])
    repeat = changed_fraction(shots["home"], shots["home_again"])
    print("drawn %.4f (> %g), changed t=%g s vs %g s: %.4f (> %g), repeat: %.5f (< %g)"
          % (drawn, MIN_DRAWN, T_HOME_S, T_FORWARD_S, moved, MIN_CHANGED, repeat,
             MAX_REPEAT_CHANGED))
    if drawn <= MIN_DRAWN:
        failures.append("nothing drawn: %.4f of the pixels differ from the corner" % drawn)
    if moved <= MIN_CHANGED:
        failures.append("the screenshots at %g s and %g s differ in %.4f of the pixels only"
                        % (T_HOME_S, T_FORWARD_S, moved))
    if repeat >= MAX_REPEAT_CHANGED:
        failures.append("the same time drawn twice differs in %.5f of the pixels" % repeat)
    collision = screenshot(chromium, profile, index + "?t=%g&paused=1&collision=1" % T_HOME_S,
                           os.path.join(a.work, "collision.png"))
    shapes_vs_visuals = changed_fraction(shots["home"], collision)
    print("collision shapes vs visuals at t=%g s: %.4f (> %g)"
          % (T_HOME_S, shapes_vs_visuals, MIN_CHANGED))
    if shapes_vs_visuals <= MIN_CHANGED:
        failures.append("the collision shapes and the visuals look the same: %.4f"
                        % shapes_vs_visuals)

    second_dir, beside_dir = os.path.join(a.work, "run_nc"), os.path.join(a.work, "beside")
    run([a.aerowrench, "run", os.path.join(a.source, "experiments/manipulation/arm_swing.yaml"),
         "--out", second_dir, "--set", "duration_s=7", "--no-compensation"])
    run([a.aerowrench, "replay", run_dir, "--beside", second_dir, "--out", beside_dir])
    beside = "file://" + os.path.abspath(os.path.join(beside_dir, "index.html"))
    attrs, status, console_errors = page_state(chromium, profile, beside + "?t=5.5&paused=1")
    print("beside DOM:", attrs, "status:", status.strip())
    if attrs.get("data-status") != "ready" or attrs.get("data-errors") != "0" or console_errors:
        failures.append("the beside page: " + repr(attrs) + " " + status + " " +
                        " | ".join(console_errors))
    picture = screenshot(chromium, profile, beside + "?t=5.5&paused=1",
                         os.path.join(a.work, "beside.png"))
    corner = picture[5, 5]
    half = picture.shape[1] // 2
    for side, part in (("left", picture[:, :half]), ("right", picture[:, half:])):
        share = float(np.mean(np.any(np.abs(part - corner) > 0.15, axis=2)))
        print("beside, %s half drawn: %.4f (> %g)" % (side, share, MIN_DRAWN / 2))
        if share <= MIN_DRAWN / 2:
            failures.append("the beside page's %s half shows nothing: %.4f" % (side, share))
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
