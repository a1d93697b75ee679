"""The WebSocket server's decisions without a socket: which frames each stream client gets
(bridge/ws_stream.py) and which requests are answered with what (bridge/ws_policy.py).

The expectations follow the rules the modules state: a client with a send in flight gets only the
newest frame (latest frame wins), a keeping-up client gets every frame (at most ``BURST`` queued),
a late joiner starts from the current frame; a token is needed on every route, by query or by the
page's cookie, which is named after the port.
"""
from __future__ import annotations

import json
from http import HTTPStatus

from posebridge.ws_policy import Policy
from posebridge.ws_stream import BURST, Stream, finite, hello_text

H = {"host": "127.0.0.1:8765"}


def test_a_slow_client_gets_only_the_newest_frame_while_a_fast_one_gets_every_frame():
    s = Stream()
    s.join("fast")
    s.join("slow")
    got_fast = []
    for i in range(1, 101):
        wake = s.publish(f"f{i}")
        assert set(wake) == {"fast", "slow"}
        got_fast.append(s.next_frame("fast"))
        s.frame_sent("fast")
        if i == 1:
            assert s.next_frame("slow") == "f1"     # its socket then stays full: f1 is in flight
    assert got_fast == [f"f{i}" for i in range(1, 101)]
    assert not s.idle("slow") and s.idle("fast")
    s.frame_sent("slow")                            # it finally took f1: the next is the newest
    assert s.next_frame("slow") == "f100" and s.next_frame("slow") is None
    st = s.stats()
    # f2..f99 were each replaced by the next frame while f1 was in flight.
    assert st["per_client"] == [{"sent": 100, "dropped": 0}, {"sent": 1, "dropped": 98}]
    assert st["clients"] == 2 and st["published"] == 100 and st["sent"] == 101 and st["dropped"] == 98


def test_a_keeping_up_client_queues_a_burst_in_order_then_drops_the_oldest():
    s = Stream()
    s.join(1)
    for i in range(BURST + 2):
        s.publish(str(i))
    frames = []
    while (f := s.next_frame(1)) is not None:
        frames.append(f)
        s.frame_sent(1)
    assert frames == [str(i) for i in range(2, BURST + 2)]
    assert s.stats()["per_client"] == [{"sent": BURST, "dropped": 2}]


def test_a_late_joiner_starts_from_the_current_frame_and_a_leaver_gets_nothing():
    s = Stream()
    assert s.join("early") is False and s.next_frame("early") is None   # nothing published yet
    s.remember("a")            # published while no client listened: only kept for the next joiner
    s.remember("b")
    assert s.next_frame("early") is None and s.published == 2
    assert s.join("late") is True and s.next_frame("late") == "b"
    s.leave("early")
    assert s.publish("c") == ["late"] and s.next_frame("early") is None and not s.idle("early")
    s.frame_sent("early")      # a report for a client that left changes nothing
    assert s.stats()["clients"] == 1 and s.clients == 1


def test_the_hello_comes_first_with_finite_telemetry_or_the_error():
    hello = {"format": "posebridge.pose", "version": 1, "type": "ignored"}
    assert json.loads(hello_text(hello, None)) == {"type": "hello", "format": "posebridge.pose", "version": 1}
    text = hello_text(hello, lambda: {"fps": float("nan"), "lag": [1.5, float("inf")]})
    assert text.index('"type"') < text.index('"format"')
    assert json.loads(text)["status"] == {"fps": None, "lag": [1.5, None]}

    def broken() -> dict:
        raise RuntimeError("no telemetry")
    assert json.loads(hello_text(hello, broken))["status"] == {"error": "no telemetry"}
    assert finite({"a": (1.0, float("-inf"))}) == {"a": [1.0, None]}


def test_the_token_is_needed_on_every_route_by_query_or_by_this_ports_cookie():
    pol = Policy("127.0.0.1", 8765, "s3cret", (), frozenset({"/", "/index.html", "/viewer/viewer.js"}))
    for target in ("/ws", "/status", "/avatar.vrm", "/", "/viewer/viewer.js", "/nothing"):
        d = pol.decide("GET", target, H)
        assert (d.route, d.status) == ("refuse", HTTPStatus.FORBIDDEN), target
        assert pol.decide("GET", target + "?token=wrong", H).status == HTTPStatus.FORBIDDEN
    assert pol.decide("GET", "/ws?token=s3cret", H).route == "ws"
    page = pol.decide("GET", "/?token=s3cret", H)
    assert page.route == "file" and page.path == "/"
    assert page.set_cookie == "posebridge_token_8765=s3cret; Path=/; HttpOnly; SameSite=Strict"
    # Only the page sets the cookie; the files it loads are let in by it, under this port's name only.
    assert pol.decide("GET", "/viewer/viewer.js?token=s3cret", H).set_cookie is None
    assert pol.decide("GET", "/viewer/viewer.js", {**H, "cookie": "posebridge_token_8765=s3cret"}).route == "file"
    assert pol.decide("GET", "/viewer/viewer.js", {**H, "cookie": "posebridge_token_8766=s3cret"}).status == 403
    assert pol.decide("GET", "/viewer/viewer.js", {**H, "cookie": "posebridge_token_8765=nope"}).status == 403
    assert pol.decide("GET", "/viewer/viewer.js", {**H, "cookie": "\x00;;=bad"}).status == 403
    # Without a token nothing needs one, and no cookie is set.
    open_pol = Policy("127.0.0.1", 8765, None, (), frozenset({"/"}))
    d = open_pol.decide("GET", "/", H)
    assert d.route == "file" and d.set_cookie is None


def test_routes_name_their_response_kind():
    pol = Policy("127.0.0.1", 8765, None, (), frozenset({"/viewer/a.js"}), avatar=False)
    assert pol.decide("GET", "/status", H).route == "status"
    assert pol.decide("GET", "/viewer/a.js?x=1#frag", H).path == "/viewer/a.js"
    for target in ("/viewer/../pyproject.toml", "/viewer/b.js", "/viewer", "//etc/passwd"):
        d = pol.decide("GET", target, H)
        assert (d.route, d.status, d.text) == ("refuse", HTTPStatus.NOT_FOUND, "posebridge: not found\n"), target
    none = pol.decide("GET", "/avatar.vrm", H)
    assert none.status == HTTPStatus.NOT_FOUND and "no avatar is configured" in none.text
    assert Policy("127.0.0.1").decide("GET", "/avatar.vrm", H).route == "avatar"   # an avatar by default
    # POST /calibrate: the query's what, a 400 for another value, a 503 while no solver is there.
    assert pol.decide("POST", "/calibrate", H).what is None
    assert pol.decide("POST", "/calibrate?what=face", H).what == "face"
    assert pol.decide("POST", "/calibrate?what=camera", H).route == "calibrate"
    bad = pol.decide("POST", "/calibrate?what=feet", H)
    assert bad.status == HTTPStatus.BAD_REQUEST and bad.text == "posebridge: /calibrate?what= takes camera or face\n"
    off = pol.decide("POST", "/calibrate?what=feet", H, can_calibrate=False)
    assert off.status == HTTPStatus.SERVICE_UNAVAILABLE and "no solver" in off.text
