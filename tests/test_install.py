"""posebridge as a user gets it: the vendored viewer modules, and a wheel installed into a fresh venv.

The viewer's three.js and three-vrm modules are committed under bridge/viewer/vendor (``./dev.sh
vendor`` copies them from node_modules) and ship as package data, so an installed posebridge serves
its viewer with no Node.js. Oracles: package-lock.json (the versions npm pins), node_modules (what
``npm ci`` installs from it, when present) and a real headless Chromium loading the page that the
installed ``posebridge run`` serves.
"""
from __future__ import annotations

import json
import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import sysconfig
import time
import urllib.request
from pathlib import Path

import pytest

from posebridge.viewer_files import VENDOR_DIR, VIEWER_DIR

ROOT = Path(__file__).resolve().parents[1]
NODE_MODULES = ROOT / "node_modules"
CHROMIUM = "/usr/bin/chromium"
ARGS = ["--no-sandbox", "--disable-gpu", "--disable-background-networking", "--disable-component-update",
        "--disable-sync", "--no-first-run"]

# import … from 'x' / export … from 'x' / import 'x' (the vendored files have no dynamic import()).
_IMPORT = re.compile(r"""(?:\bimport|\bexport)\s*(?:[\w*{}\s,$]*?\sfrom\s*)?["']([^"']+)["']""")


def _vendored() -> set[str]:
    return {p.relative_to(VENDOR_DIR).as_posix() for p in VENDOR_DIR.rglob("*") if p.is_file()} - {"README.md"}


def _dev_sh_list() -> set[str]:
    """The VENDOR_FILES array in dev.sh: what ``./dev.sh vendor`` copies."""
    m = re.search(r"^VENDOR_FILES=\((.*?)^\)", (ROOT / "dev.sh").read_text(), re.S | re.M)
    assert m, "dev.sh has no VENDOR_FILES=( … ) list"
    return set(m.group(1).split())


def test_vendored_modules_are_the_npm_lock_files():
    lock = json.loads((ROOT / "package-lock.json").read_text())["packages"]
    assert _vendored() == _dev_sh_list(), "bridge/viewer/vendor differs from dev.sh's list: run ./dev.sh vendor"
    for pkg in ("three", "@pixiv/three-vrm"):
        meta = json.loads((VENDOR_DIR / pkg / "package.json").read_text())
        assert meta["version"] == lock[f"node_modules/{pkg}"]["version"], \
            f"{pkg} {meta['version']} vendored, the lock has another version: run ./dev.sh vendor"
        assert meta["license"] == "MIT" and "MIT License" in (VENDOR_DIR / pkg / "LICENSE").read_text()
    if not (NODE_MODULES / "three" / "package.json").is_file():
        pytest.skip("node_modules missing (`npm ci`): the versions match the lock; the bytes are not compared")
    for rel in sorted(_vendored()):
        assert (VENDOR_DIR / rel).read_bytes() == (NODE_MODULES / rel).read_bytes(), \
            f"bridge/viewer/vendor/{rel} differs from node_modules: run ./dev.sh vendor"


def test_every_module_the_viewer_imports_is_vendored():
    """The import map and every relative import resolve to a file the server serves at /vendor/."""
    html = (VIEWER_DIR / "index.html").read_text()
    imports = json.loads(re.search(r'<script type="importmap">(.*?)</script>', html, re.S).group(1))["imports"]

    def resolve(spec: str, base: str) -> str:
        if spec.startswith(("./", "../", "/")):
            return os.path.normpath(os.path.join(os.path.dirname(base), spec)) if not spec.startswith("/") else spec
        for key in sorted(imports, key=len, reverse=True):  # the longest matching key wins
            if spec == key or (key.endswith("/") and spec.startswith(key)):
                return imports[key] + spec[len(key):]
        raise AssertionError(f"{base}: imports {spec!r}, which the import map does not name")

    todo, seen = ["/viewer/viewer.js"], set()
    while todo:
        url = todo.pop()
        if url in seen:
            continue
        seen.add(url)
        path = VIEWER_DIR / url[len("/viewer/"):] if url.startswith("/viewer/") else VENDOR_DIR / url[len("/vendor/"):]
        assert url.startswith(("/viewer/", "/vendor/")) and path.is_file(), f"{url} is not shipped"
        todo += [resolve(s, url) for s in _IMPORT.findall(path.read_text(encoding="utf-8"))]
    loaded = {u[len("/vendor/"):] for u in seen if u.startswith("/vendor/")}
    assert "three/build/three.core.js" in loaded and "@pixiv/three-vrm/lib/three-vrm.module.js" in loaded
    # Nothing is vendored that the page does not load (apart from licences and package.json).
    assert {f for f in _vendored() if f.endswith(".js")} == loaded


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def _run(cmd: list[str], **kw) -> subprocess.CompletedProcess:
    return subprocess.run(cmd, capture_output=True, text=True, timeout=600, **kw)


def test_installed_wheel_serves_a_working_viewer(tmp_path):
    """Build a wheel from the repository's files alone (no node_modules), install it into a fresh
    venv, run ``posebridge run`` from another folder and load its viewer in headless Chromium."""
    playwright_api = pytest.importorskip("playwright.sync_api")
    if not Path(CHROMIUM).exists():
        pytest.skip("Debian chromium missing: apt-get install -y chromium")
    # A fresh clone's files: tracked and untracked-but-not-ignored (node_modules, .venv are ignored).
    listed = _run(["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others", "--exclude-standard"])
    if listed.returncode != 0:
        pytest.skip(f"not a git checkout: {listed.stderr.strip()}")
    src = tmp_path / "src"
    for rel in filter(None, listed.stdout.split("\0")):
        if (ROOT / rel).is_file():
            (src / rel).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(ROOT / rel, src / rel)
    assert not (src / "node_modules").exists()
    # Offline build with this environment's setuptools (the test extra pins one new enough).
    built = _run([sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--no-index",
                  "-q", "-w", str(tmp_path / "dist"), str(src)])
    wheels = sorted((tmp_path / "dist").glob("posebridge-*.whl"))
    if built.returncode != 0 or not wheels:
        pytest.skip(f"pip cannot build the wheel here: {(built.stderr or built.stdout).strip().splitlines()[-1:]}")
    venv = tmp_path / "venv"
    assert _run([sys.executable, "-m", "venv", "--without-pip", str(venv)]).returncode == 0
    py = venv / "bin" / "python"
    inst = _run([sys.executable, "-m", "pip", "--python", str(py), "install", "--no-deps", "--no-index", "-q",
                 str(wheels[0])])
    assert inst.returncode == 0, inst.stderr
    # Dependencies (numpy, numba, websockets, …) from this environment, so the test needs no network:
    # a .pth appends its site-packages after the venv's own (whose posebridge comes first).
    site = Path(_run([str(py), "-c", "import sysconfig; print(sysconfig.get_path('purelib'))"]).stdout.strip())
    (site / "_test_deps.pth").write_text(sysconfig.get_path("purelib") + "\n")
    where = _run([str(py), "-c", "import posebridge.viewer_files as w, posebridge.sources as s; "
                  "print(w.VENDOR_DIR); print(s.SAMPLE_RECORDING)"], cwd=tmp_path)
    vendor_dir, sample = (Path(line) for line in where.stdout.split())
    assert vendor_dir.is_relative_to(site) and sample.is_relative_to(site) and sample.is_file(), where
    assert (vendor_dir / "three" / "LICENSE").is_file() and (vendor_dir / "@pixiv" / "three-vrm" / "LICENSE").is_file()

    port = _free_port()
    work = tmp_path / "elsewhere"
    work.mkdir()
    env = dict(os.environ, PYTHONUNBUFFERED="1")
    proc = subprocess.Popen([str(venv / "bin" / "posebridge"), "run", "--source", str(sample), "--loop",
                             "--no-vmc", "--ws", f"127.0.0.1:{port}", "--duration", "600"],
                            cwd=work, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    errors: list[str] = []
    try:
        deadline = time.monotonic() + 300  # the first run compiles the solver (numba) in the new venv
        while True:
            try:
                with urllib.request.urlopen(f"http://127.0.0.1:{port}/status", timeout=5) as r:
                    json.load(r)
                break
            except OSError:
                assert proc.poll() is None, proc.stdout.read()
                assert time.monotonic() < deadline, "posebridge run did not start serving"
                time.sleep(0.5)
        with playwright_api.sync_playwright() as p:
            browser = p.chromium.launch(executable_path=CHROMIUM, args=ARGS)
            page = browser.new_page(viewport={"width": 640, "height": 480})
            origin = f"http://127.0.0.1:{port}/"
            page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
            page.on("pageerror", lambda e: errors.append(f"pageerror: {e}"))
            page.on("request", lambda r: None if r.url.startswith((origin, "blob:" + origin, "data:"))
                    else errors.append(f"request outside the server: {r.url}"))
            page.on("response", lambda r: errors.append(f"{r.status} {r.url}") if r.status >= 400 else None)
            page.goto(origin)
            try:
                page.wait_for_function("window.__posebridge && window.__posebridge.vrmLoaded "
                                       "&& window.__posebridge.framesApplied >= 30", timeout=120_000)
            except playwright_api.TimeoutError:
                errors.append("timed out waiting for the avatar and 30 frames")
            state = page.evaluate("window.__posebridge")
            browser.close()
    finally:
        proc.send_signal(signal.SIGINT)
        try:
            out, _ = proc.communicate(timeout=30)
        except subprocess.TimeoutExpired:
            proc.kill()
            out, _ = proc.communicate()
    assert not errors, (errors, state, out[-2000:])
    assert state["connected"] and state["avatar"] == "VRM 1.0" and state["bonesApplied"] > 0, state
    assert "Traceback" not in out, out
