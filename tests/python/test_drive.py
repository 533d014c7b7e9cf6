# `grader-sim drive` headless (issue 17): under Xvfb on Mesa's software GL, a key script
# accelerates, presses the AWD button, steers, shifts up, locks the rear differential, changes
# mode and direction, loads the blade (then changes camera and shows the help, which must not
# upset the run); the CSV must show each input taking effect,
# the screenshot must be a frame of the machine, and without a display the command must fail in
# one line with exit 2. Run by ctest's RenderDriveWindow test (under xvfb-run); about 10 s.
import csv
import json
import os
import struct
import zlib

import numpy as np

from conftest import cli

SCENARIO = """<scenario name="drive" duration="60">
  <hydraulics config="single_pump_divider"/>
  <schedule><at t="0" gear="2" throttle="0" awd="0" mode="work"/></schedule>
</scenario>
"""
# Held keys move their lever at drive_controls.h's rates: throttle 50 %/s, steering 20 deg/s.
KEYS = """# t_s key action
0.5 w down
1.0 f tap
1.5 w up
2.5 d down
3.5 d up
4.2 e tap
4.4 l tap
4.5 b down
4.6 m tap
4.7 b up
4.8 r tap
4.9 c tap
4.9 h tap
"""


def read_png(path):
    """RGB pixels of an 8-bit RGB PNG (any deflate; filter type 0 rows, as drive writes)."""
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n"
    pos, idat, w, h = 8, b"", 0, 0
    while pos < len(data):
        n, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + n]
        assert zlib.crc32(kind + body) == struct.unpack(">I", data[pos + 8 + n:pos + 12 + n])[0]
        if kind == b"IHDR":
            w, h, depth, colour = struct.unpack(">IIBB", body[:10])
            assert (depth, colour) == (8, 2)
        elif kind == b"IDAT":
            idat += body
        pos += 12 + n
    raw = np.frombuffer(zlib.decompress(idat), dtype=np.uint8).reshape(h, 1 + 3 * w)
    assert (raw[:, 0] == 0).all()
    return raw[:, 1:].reshape(h, w, 3).astype(int)


def columns(path):
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    return {name: np.array([float(r[j]) for r in rows[1:]]) for j, name in enumerate(rows[0])}


def test_drive_window_key_script_csv_and_screenshot(write, tmp_path):
    sc = write("drive.xml", SCENARIO)
    keys = write("keys.txt", KEYS)
    shot = str(tmp_path / "shot.png")
    out = tmp_path / "out"
    rc, stdout, err = cli("drive", sc, "--keys", keys, "--screenshot", shot, "--at", "4", "--exit-at", "5",
                          "--size", "640x360", "--speed", "0", "-o", str(out))
    assert rc == 0, err
    c = columns(out / "timeseries.csv")
    t = c["t_s"]
    assert t[-1] == 5.0
    # Throttle: 0 until W goes down at 0.5 s, then 50 %/s for the second it is held -> 50 %
    # (to 0.01 %: the lever moves a whole step at a time).
    assert (c["throttle_pct"][t <= 0.5] == 0).all()
    assert abs(c["throttle_pct"][np.searchsorted(t, 1.0)] - 25) < 0.2
    assert (np.abs(c["throttle_pct"][t >= 1.5] - 50) < 0.01).all()
    assert c["engine_speed_rpm"][-1] > 1200  # eq. 3.1: 800 + 14 * 50 = 1500 rpm desired
    assert c["vehicle_speed_kmh"][-1] > 2
    # AWD: the button from 1.0 s, and the ECU puts the front drive to work after it.
    assert (c["awd_button"][t < 0.99] == 0).all() and (c["awd_button"][t > 1.01] == 1).all()
    assert c["awd_active"][t > 1.01].max() == 1 and (c["awd_active"][t < 0.99] == 0).all()
    assert c["front_torque_actual_Nm"][t > 2].max() > 100
    # Steering: D held 2.5..3.5 s at 20 deg/s -> -20 deg (to the right), and the frame follows.
    assert (c["steer_cmd_deg"][t <= 2.5] == 0).all()
    assert (np.abs(c["steer_cmd_deg"][t >= 3.5] + 20) < 0.05).all()
    assert c["articulation_deg"][-1] < -10
    # The front frame (rear frame heading + articulation) now points right of where it did. (The
    # rear frame first yaws the other way, as an articulated frame does when it starts to steer.)
    front_heading = c["heading_deg"] + c["articulation_deg"]
    assert front_heading[-1] < front_heading[np.searchsorted(t, 2.5)] - 5
    # Gear up F2 -> F3 at 4.2 s, rear differential lock at 4.4 s. (The t = 0 row shows the
    # settling's inputs, neutral and braked, as `run`'s does.)
    assert (c["gear"][(t > 0) & (t < 4.19)] == 2).all() and (c["gear"][(t > 4.21) & (t < 4.79)] == 3).all()
    assert (c["rear_diff_lock"][t < 4.39] == 0).all() and (c["rear_diff_lock"][t > 4.41] == 1).all()
    # Mode work -> travel at 4.6 s; the direction lever at 4.8 s: F3 -> R3.
    assert (c["mode"][(t > 0) & (t < 4.59)] == 1).all() and (c["mode"][t > 4.61] == 2).all()
    assert (c["gear"][t > 4.81] == -3).all()
    # Blade draft: B held 4.5..4.7 s at 20 kN/s -> 4 kN (to 10 N: whole steps).
    assert (c["blade_force_N"][t <= 4.5] == 0).all() and (np.abs(c["blade_force_N"][t >= 4.7] - 4000) < 10).all()
    s = json.loads((out / "summary.json").read_text())
    assert s["complete"] is True and abs(s["duration_s"] - 5.0) < 1e-9

    img = read_png(shot)
    assert img.shape == (360, 640, 3)
    assert img.std() > 20  # not a blank or single-colour frame
    # The machine's yellow paint (models/grader.xml, rgba 0.95 0.75 0.1) fills part of the centre
    # of the frame, away from the HUD's corners. Shaded, so a loose test: red and green well
    # above blue.
    centre = img[90:270, 160:480]
    r, g, b = centre[..., 0], centre[..., 1], centre[..., 2]
    yellow = (r > 110) & (g > 70) & (r - b > 80) & (g - b > 40)
    assert yellow.mean() > 0.02, yellow.mean()


def test_drive_rejects_a_bad_key_script_in_one_line(write, tmp_path):
    sc = write("drive.xml", SCENARIO)
    keys = write("keys.txt", "0.5 w down\n0.7 warp down\n")
    rc, out, err = cli("drive", sc, "--keys", keys, "-o", str(tmp_path / "out"))
    assert rc == 2 and err.startswith(keys + ":2: unknown key (got \"warp\"") and err.count("\n") == 1
    paused = write("pause.txt", "0.5 w down\n1 p tap\n")  # would stop the clock it runs on
    rc, _, err = cli("drive", sc, "--keys", paused, "-o", str(tmp_path / "out"))
    assert rc == 2 and err.startswith(paused + ":2: pause cannot be scripted"), err
    assert not (tmp_path / "out").exists()


def test_drive_without_a_display_fails_in_one_line(write, tmp_path):
    sc = write("drive.xml", SCENARIO)
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    rc, _, err = cli("drive", sc, "-o", str(tmp_path / "out"), env=env)
    assert rc == 2, err
    assert err.startswith("drive: cannot open a window") and err.count("\n") == 1, err
    assert not (tmp_path / "out").exists()


def test_key_names_as_the_help_writes_them(write, tmp_path):
    """Key names are case-insensitive and take the help's spellings (W, Space, Esc): lines 1-3
    parse, so the first error is line 4's."""
    sc = write("drive.xml", SCENARIO)
    keys = write("keys.txt", "0.5 W down\n0.6 Space tap\n0.7 Esc tap\n0.8 warp down\n")
    rc, _, err = cli("drive", sc, "--keys", keys, "-o", str(tmp_path / "out"))
    assert rc == 2 and err.startswith(keys + ":4: unknown key (got \"warp\""), err


def test_drive_stops_on_sigterm_with_whole_rows(write, tmp_path):
    # SIGTERM (a session's end, a batch system) ends the drive at the end of a step (issue 26):
    # exit 143, whole rows, summary.json "complete": false, "terminated": "SIGTERM".
    import signal
    import subprocess
    import time

    from conftest import BIN

    path = write("drive_term.xml", SCENARIO.replace('duration="60"', 'duration="100000"'))
    out = tmp_path / "term"
    p = subprocess.Popen([BIN, "drive", path, "--speed", "0", "--size", "320x180", "-q", "-o", str(out)],
                         stderr=subprocess.PIPE, text=True)
    while not (out / "timeseries.csv").exists() or (out / "timeseries.csv").stat().st_size == 0:
        assert p.poll() is None, p.stderr.read()
        time.sleep(0.05)
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 143, err
    assert err.startswith("terminated by SIGTERM at t=") and err.count("\n") == 1, err
    summary = json.loads((out / "summary.json").read_text())
    assert summary["complete"] is False and summary["terminated"] == "SIGTERM"
    text = (out / "timeseries.csv").read_text()
    assert text.endswith("\n")
    rows = list(csv.reader(text.splitlines()))
    assert len(rows) > 1 and all(len(r) == len(rows[0]) for r in rows)
