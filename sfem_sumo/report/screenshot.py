"""Render an HTML report to a PNG with headless Chromium (Debian's ``/usr/bin/chromium``).

    python -m sfem_sumo.report.screenshot REPORT.html OUT.png [--window-size 1400,3000]

Uses a throw-away profile and turns off everything that could reach the network. Exits 2 when
Chromium is absent, 1 when it fails or writes no PNG.
"""

from __future__ import annotations

import argparse
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path


def find_chromium() -> str | None:
    for name in ("chromium", "chromium-browser"):
        found = shutil.which(name)
        if found:
            return found
    return "/usr/bin/chromium" if Path("/usr/bin/chromium").exists() else None


def screenshot(
    report: Path,
    out: Path,
    window_size: str = "1400,3000",
    timeout: float = 120,
    chromium: str | None = None,
) -> subprocess.CompletedProcess:
    exe = chromium or find_chromium()
    if exe is None:
        raise FileNotFoundError("chromium not found; install it with: apt-get install -y chromium")
    out = out.resolve()
    out.parent.mkdir(parents=True, exist_ok=True)
    out.unlink(missing_ok=True)
    with tempfile.TemporaryDirectory(prefix="sfem-chromium-") as profile:
        cmd = [
            exe,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--disable-quic",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            "--hide-scrollbars",
            f"--user-data-dir={profile}",
            f"--screenshot={out}",
            f"--window-size={window_size}",
            report.resolve().as_uri(),
        ]
        env = dict(os.environ, HOME=profile)  # keep Chromium's caches out of the real home
        return subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, env=env)


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(
        description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter
    )
    ap.add_argument("report", type=Path)
    ap.add_argument("out", type=Path)
    ap.add_argument(
        "--window-size", default="1400,3000", help="W,H in CSS pixels (default 1400,3000)"
    )
    ap.add_argument("--timeout", type=float, default=120)
    args = ap.parse_args(argv)
    if not args.report.is_file():
        print(f"no such report: {args.report}", file=sys.stderr)
        return 1
    try:
        r = screenshot(args.report, args.out, args.window_size, args.timeout)
    except FileNotFoundError as e:
        print(e, file=sys.stderr)
        return 2
    except subprocess.TimeoutExpired:
        print(f"chromium did not finish within {args.timeout:g} s", file=sys.stderr)
        return 1
    if r.returncode != 0 or not args.out.is_file() or args.out.stat().st_size == 0:
        print(f"chromium failed (exit {r.returncode}):\n{r.stdout}{r.stderr}", file=sys.stderr)
        return 1
    print(args.out)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
