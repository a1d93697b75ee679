"""What the WebSocket/viewer server accepts, decided without sockets (bridge/ws_server.py does the I/O).

- :class:`Policy`: which requests are let in. A request must name one of the bound host names in
  its ``Host`` header (``127.0.0.1``, ``localhost``, ``::1``, the configured host) — a web page
  reached through DNS rebinding names its own domain and is refused; a bind other machines reach
  (``--allow-remote``, which needs a token) answers any name. A browser's ``Origin`` must be the
  page's own origin or one given with ``--allow-origin``; ``null`` and every other origin are
  refused, so another web page cannot open the stream. When a token is set every route needs it:
  ``?token=…``, or the cookie the viewer page sets when it is opened with the token (its module
  and style files are fetched without a query string).
- Which response a request that is let in gets (:class:`Decision`): the stream, a file of the fixed
  table, the avatar, ``/status``, ``POST /calibrate[?what=camera|face]``, or a refusal with its
  status and one line — 404 when no avatar is configured, 503 when no solver can be calibrated.

Everything here is pure: strings in, decisions out. Which frames each stream client gets is
bridge/ws_stream.py's decision.
"""
from __future__ import annotations

import hmac
from dataclasses import dataclass
from http import HTTPStatus
from http.cookies import CookieError, SimpleCookie
from urllib.parse import parse_qs, urlsplit

#: Host names every loopback server answers to (the address it binds is added).
LOOPBACK_NAMES = frozenset({"127.0.0.1", "localhost", "::1"})
_WILDCARD = frozenset({"", "0.0.0.0", "::"})


@dataclass(frozen=True)
class Decision:
    """What to do with one request.

    route: ``"ws"`` (the WebSocket handshake), ``"file"`` (``path`` is a key of the file table),
        ``"avatar"``, ``"status"``, ``"calibrate"`` (POST: re-estimate the camera's tilt, or with
        ``what`` ``"camera"`` or ``"face"``), or ``"refuse"`` (answer ``status`` with ``text``).
    set_cookie: a ``Set-Cookie`` value to send with the response (the token, for the viewer's files).
    what: for ``"calibrate"``, the query's ``what`` (None when it gives none).
    """

    route: str
    path: str = ""
    status: HTTPStatus = HTTPStatus.OK
    text: str = ""
    set_cookie: str | None = None
    what: str | None = None


def _refuse(status: HTTPStatus, text: str) -> Decision:
    return Decision("refuse", status=status, text=f"posebridge: {text}\n")


def host_name(host_header: str) -> str | None:
    """The name part of a ``Host`` header (``[::1]:8765`` → ``::1``), lower case; None if malformed."""
    h = host_header.strip().lower()
    if not h:
        return None
    if h.startswith("["):
        end = h.find("]")
        if end < 0 or (h[end + 1:] and not h[end + 1:].startswith(":")):
            return None
        name, rest = h[1:end], h[end + 2:]
    else:
        name, _, rest = h.partition(":")
    if rest and not rest.isdigit():
        return None
    return name or None


def normalise_origin(origin: str) -> str | None:
    """``scheme://host[:port]`` in lower case without a trailing slash or path; None if it is not one."""
    try:
        parts = urlsplit(origin.strip())
        port = parts.port
    except ValueError:
        return None
    if parts.scheme not in ("http", "https") or not parts.hostname or parts.path not in ("", "/") \
            or parts.query or parts.fragment or parts.username or parts.password:
        return None
    host = parts.hostname.lower()
    host = f"[{host}]" if ":" in host else host
    return f"{parts.scheme}://{host}" + (f":{port}" if port is not None else "")


@dataclass
class Policy:
    """Which requests the server answers (see the module docstring).

    bound_host: the host given for the bind (``127.0.0.1``, ``localhost``, ``0.0.0.0``…).
    port: the port listened on (the cookie name carries it: two servers on one machine keep apart).
    token: the secret, or None (then no route needs one).
    allow_origins: extra ``Origin`` values allowed (``--allow-origin https://me.example:8080``).
    files: the request paths served from files (the server's fixed table).
    remote: the bind is reachable from other machines (``--allow-remote``, which needs a token):
        any host name is answered, since other machines name this one as they know it; the token
        keeps web pages out (a DNS-rebound page has neither it nor its cookie, which is this
        host's).
    avatar: whether an avatar is configured (``/avatar.vrm`` is a 404 otherwise).
    """

    bound_host: str
    port: int = 0
    token: str | None = None
    allow_origins: tuple[str, ...] = ()
    files: frozenset[str] = frozenset()
    remote: bool = False
    avatar: bool = True

    def __post_init__(self) -> None:
        origins = []
        for o in self.allow_origins:
            n = normalise_origin(o)
            if n is None:
                raise ValueError(f"--allow-origin {o!r}: expected an origin like https://example.com:8080")
            origins.append(n)
        self._origins = frozenset(origins)
        self._any_host = self.remote or self.bound_host.strip("[]") in _WILDCARD
        self._hosts = LOOPBACK_NAMES | {self.bound_host.strip("[]").lower()}

    @property
    def cookie_name(self) -> str:
        return f"posebridge_token_{self.port}"

    def host_allowed(self, host_header: str | None) -> bool:
        if host_header is None:
            return False
        name = host_name(host_header)
        return name is not None and (self._any_host or name in self._hosts)

    def origin_allowed(self, origin: str | None, host_header: str) -> bool:
        """No Origin (not a browser, or a same-origin navigation) is allowed; otherwise the page's own
        origin (``http(s)://`` + the Host it asked for) or one of ``allow_origins``."""
        if origin is None:
            return True
        n = normalise_origin(origin)
        if n is None:     # "null" (a sandboxed frame, a file: page) and anything malformed
            return False
        if n in self._origins:
            return True
        own = host_header.strip().lower()
        return n in (f"http://{own}", f"https://{own}")

    def authorized(self, query: str, cookie_header: str | None) -> tuple[bool, bool]:
        """(allowed, by the query): whether the token was given, and whether in ``?token=``."""
        if self.token is None:
            return True, False
        want = self.token.encode()
        given = parse_qs(query).get("token", [None])[0]
        if given is not None and hmac.compare_digest(given.encode(), want):
            return True, True
        if cookie_header:
            try:
                jar = SimpleCookie(cookie_header)
            except CookieError:
                return False, False
            c = jar.get(self.cookie_name)
            if c is not None and hmac.compare_digest(c.value.encode(), want):
                return True, False
        return False, False

    def decide(self, method: str, target: str, headers: dict[str, str], can_calibrate: bool = True) -> Decision:
        """The decision for one request. ``headers`` maps lower-case names to values (the first of
        repeated ones); ``target`` is the request target as sent; ``can_calibrate``: whether the
        server has a solver to calibrate now (it may be given one after start)."""
        # GET for everything but /calibrate, which changes the daemon's state and so is POST only
        # (an <img> or link on another page can make a GET, which carries no Origin to refuse).
        if method not in ("GET", "POST"):
            return _refuse(HTTPStatus.METHOD_NOT_ALLOWED, "only GET (and POST /calibrate) is served")
        # Origin-form only ("/path?query"); the path is split off by hand, since urlsplit would
        # read "//etc/passwd" as a host name. urlsplit still vets it: "//[x" is malformed.
        try:
            urlsplit(target)
        except ValueError:
            return _refuse(HTTPStatus.BAD_REQUEST, "malformed request target")
        if not target.startswith("/"):
            return _refuse(HTTPStatus.BAD_REQUEST, "malformed request target")
        path, _, query = target.partition("#")[0].partition("?")
        host = headers.get("host")
        if not self.host_allowed(host):
            return _refuse(HTTPStatus.FORBIDDEN, "this server answers only to its own host names "
                                                 "(127.0.0.1, localhost or the --ws host)")
        if not self.origin_allowed(headers.get("origin"), host or ""):
            return _refuse(HTTPStatus.FORBIDDEN, "requests from other web pages are refused "
                                                 "(posebridge run --allow-origin URL allows one)")
        ok, by_query = self.authorized(query, headers.get("cookie"))
        if not ok:
            return _refuse(HTTPStatus.FORBIDDEN, "a valid ?token=… is required")
        cookie = None
        if by_query and path in ("/", "/index.html"):
            # The page's own module and style requests carry no query: the cookie lets them in.
            cookie = f"{self.cookie_name}={self.token}; Path=/; HttpOnly; SameSite=Strict"
        if (path == "/calibrate") != (method == "POST"):
            return _refuse(HTTPStatus.METHOD_NOT_ALLOWED, "POST /calibrate re-estimates the camera's tilt; "
                                                         "every other route is GET")
        if path == "/calibrate":
            if not can_calibrate:
                return _refuse(HTTPStatus.SERVICE_UNAVAILABLE, "this server has no solver to calibrate")
            # ?what=face: the neutral face (posebridge calibrate face); none: the camera's tilt.
            what = parse_qs(query).get("what", [None])[0]
            if what not in (None, "camera", "face"):
                return _refuse(HTTPStatus.BAD_REQUEST, "/calibrate?what= takes camera or face")
            return Decision("calibrate", path, what=what)
        if path == "/ws":
            return Decision("ws", path)
        if path == "/status":
            return Decision("status", path)
        if path == "/avatar.vrm":
            if not self.avatar:
                return _refuse(HTTPStatus.NOT_FOUND, "no avatar is configured (--avatar FILE.vrm)")
            return Decision("avatar", path)
        if path in self.files:
            return Decision("file", path, set_cookie=cookie)
        return _refuse(HTTPStatus.NOT_FOUND, "not found")
