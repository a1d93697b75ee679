"""The viewer in a real headless Chromium shows root motion (issue 17): a pose whose hips stand 1 m to
the avatar's left and 0.8 m ahead puts the avatar there over the floor grid, and the camera follows it
(test_viewer.py's setup: Debian chromium driven by Python playwright)."""
from __future__ import annotations

import numpy as np

from posebridge.core import quat
from posebridge.core.pose import Pose
from posebridge.protocols.pose_file import PoseHeader
from posebridge.protocols.vrm import load_avatar
from posebridge.protocols.ws_messages import hello_message
from posebridge.ws_server import WsServer
import test_viewer  # (skips this module too where chromium is missing)
from test_viewer import VRM1, Page

browser = test_viewer.browser     # the module's headless Chromium fixture


def test_the_avatar_walks_over_the_floor(browser):
    skel = load_avatar(VRM1).skeleton
    rest = skel.rest[skel.index["hips"]].copy()
    hello = hello_message(PoseHeader(avatar=VRM1.name))
    hello["hips_rest"] = rest.tolist()
    pose = lambda hips: Pose(0.0, True, skel.names, quat.identity((len(skel.names),)), hips)  # noqa: E731
    with WsServer("127.0.0.1", 0, VRM1, hello) as srv:
        page = Page(browser, srv.url)
        try:
            page.wait("window.__posebridge && window.__posebridge.vrmLoaded && window.__posebridge.connected")
            page.shot(srv, pose(rest))
            at_rest = page.state()
            away = page.shot(srv, pose(rest + [1.0, 0.0, 0.8]))
            moved = page.state()
            # The camera eases after the avatar (0.5 s): the grid moves, the avatar comes back to the middle.
            page.page.wait_for_timeout(3000)
            followed = page.state()
            later = page.shot(srv, pose(rest + [1.0, 0.0, 0.8]))
        finally:
            page.close()
    assert not page.errors, page.errors
    d = np.array(moved["hips"]) - np.array(at_rest["hips"])
    assert np.allclose(d, [1.0, 0.0, 0.8], atol=0.01), d            # the avatar's world place (VRM 1.0: as sent)
    # Right after the move the hips are right of where they were in the picture (+X, the avatar's
    # left, is the picture's right from the front), then the camera catches up.
    x0, x1, x2 = at_rest["screen"]["hips"][0], moved["screen"]["hips"][0], followed["screen"]["hips"][0]
    assert x1 > x0 + 40 and abs(x2 - x0) < 0.25 * (x1 - x0), (x0, x1, x2)
    # The floor grid is drawn and moved under the followed avatar: the bottom of the picture changed.
    diff = np.abs(later[-120:].astype(int) - away[-120:].astype(int)).max(axis=2) > 24
    assert diff.sum() > 200, diff.sum()


def test_the_c_key_asks_the_daemon_to_recalibrate(browser):
    """"C" on the page posts /calibrate (with the page's token) and shows the answer; the server
    calls its calibrate callable once per press."""
    calls = []

    def calibrate() -> dict:
        calls.append(1)
        return {"recalibrated": True, "camera": {"tilt": {"source": "body", "pitch_deg": 19.5, "roll_deg": 0.0}}}

    hello = hello_message(PoseHeader(avatar=VRM1.name))
    with WsServer("127.0.0.1", 0, VRM1, hello, token="tok", calibrate=calibrate) as srv:
        page = Page(browser, srv.url)
        try:
            page.wait("window.__posebridge && window.__posebridge.vrmLoaded")
            page.page.keyboard.press("c")
            page.wait("window.__posebridge.calibrations === 1")
            st = page.state()
            text = page.page.inner_text("#calib")
        finally:
            page.close()
    assert not page.errors, page.errors
    assert calls == [1] and st["calibration"]["recalibrated"] is True, st["calibration"]
    assert "19.5° down" in text and "body" in text, text
