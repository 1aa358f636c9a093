"""Build the robot's interpreter for this machine: MicroPython 1.22.1's unix port as the
3pi+ 2040 runs it (32-bit, single-precision floats), from the source in
``firmware/micropython/`` (vendored, MIT: see its VENDORED.md).

    python scripts/build_micropython.py [--frozen]      # prints the executable's path

Pololu's image for the 3pi+ 2040 is MicroPython 1.22.1 on the RP2040 (a 32-bit core,
``MICROPY_FLOAT_IMPL_FLOAT``). This builds the same interpreter core for x86 in 32 bits
(``MICROPY_FORCE_32BIT``: 4-byte pointers and machine words, so the heap's block counts
are the robot's) with single-precision floats; run it with ``-X heapsize=190K`` for the
robot's heap. What it cannot be is the RP2040: its speed, its flash, Pololu's library.
Without the foreign-function, btree and TLS modules (their libraries are not vendored;
the controller uses none of them). ``--frozen``: with the controller frozen in
(``firmware/pololu_3pi_2040/manifest.py``, compiled by the mpy-cross 1.22.1 wheel), its
bytecode outside the heap as in a frozen robot image.

Needs a C compiler that builds 32-bit programs (``apt-get install gcc-multilib``) and
make. Builds into ``build/micropython-1.22.1-unix32[-frozen]/`` (make: again only what
changed); exits 2 with a message when a tool is missing.
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SOURCE = ROOT / "firmware" / "micropython"
MANIFEST = ROOT / "firmware" / "pololu_3pi_2040" / "manifest.py"
EMPTY_MANIFEST = SOURCE / "empty_manifest.py"
VERSION = "1.22.1"


def build_dir(frozen: bool = False) -> Path:
    return ROOT / "build" / (f"micropython-{VERSION}-unix32" + ("-frozen" if frozen else ""))


def _can_build_32bit() -> str | None:
    """Why a 32-bit C program cannot be built here, or None."""
    cc = shutil.which("cc") or shutil.which("gcc")
    if cc is None or shutil.which("make") is None:
        return "a C compiler and make are needed (apt-get install build-essential)"
    with tempfile.TemporaryDirectory() as tmp:
        src = Path(tmp) / "t.c"
        src.write_text("#include <stdio.h>\nint main(void) { return 0; }\n")
        proc = subprocess.run(
            [cc, "-m32", str(src), "-o", str(Path(tmp) / "t")], capture_output=True, text=True
        )
    if proc.returncode != 0:
        return "the C compiler cannot build 32-bit programs (apt-get install gcc-multilib)"
    return None


def _mpy_cross() -> str:
    """The mpy-cross 1.22.1 wheel's executable, as build_mpy.py finds and checks it."""
    import importlib.util

    path = ROOT / "firmware" / "pololu_3pi_2040" / "build_mpy.py"
    spec = importlib.util.spec_from_file_location("build_mpy", path)
    assert spec is not None and spec.loader is not None
    build_mpy = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(build_mpy)
    try:
        return str(build_mpy.mpy_cross())
    except SystemExit as exc:  # missing, or another version: said in its message
        raise RuntimeError(str(exc)) from None


def build(frozen: bool = False, jobs: int = 2) -> Path:
    """Build (or bring up to date) the interpreter; its executable's path. Raises
    RuntimeError naming what is missing or what failed."""
    why = _can_build_32bit()
    if why is not None:
        raise RuntimeError(f"cannot build MicroPython {VERSION}'s unix port: {why}")
    out = build_dir(frozen)
    args = [
        "make",
        "-C",
        str(SOURCE / "ports" / "unix"),
        f"-j{jobs}",
        "VARIANT=standard",
        f"BUILD={out}",
        "MICROPY_FORCE_32BIT=1",
        # Left out: their libraries are not vendored, and the controller imports none.
        "MICROPY_PY_FFI=0",
        "MICROPY_PY_BTREE=0",
        "MICROPY_PY_SSL=0",
        "MICROPY_SSL_AXTLS=0",
        "MICROPY_SSL_MBEDTLS=0",
        f"MPY_LIB_DIR={SOURCE / 'lib' / 'micropython-lib'}",
        f"FROZEN_MANIFEST={MANIFEST if frozen else EMPTY_MANIFEST}",
        # The RP2040 build's float; an empty frozen table's initialiser warns.
        "CFLAGS_EXTRA=-DMICROPY_FLOAT_IMPL=MICROPY_FLOAT_IMPL_FLOAT"
        " -Wno-missing-field-initializers",
    ]
    # (its manifest tool asks for one even with nothing to freeze)
    args.append(f"MICROPY_MPYCROSS={_mpy_cross()}")
    if frozen:  # the robot's manifest includes its port's board manifest: none on unix
        args.append(f"MICROPY_MANIFEST_PORT_DIR={SOURCE / 'unix_boards'}")
    proc = subprocess.run(args, capture_output=True, text=True)
    exe = out / "micropython"
    if proc.returncode != 0 or not exe.is_file():
        tail = (proc.stdout + proc.stderr)[-3000:]
        raise RuntimeError(f"MicroPython {VERSION}'s unix port did not build:\n{tail}")
    return exe


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--frozen", action="store_true", help="freeze the controller in")
    ap.add_argument("--jobs", type=int, default=2)
    args = ap.parse_args()
    try:
        print(build(args.frozen, args.jobs))
    except RuntimeError as exc:
        print(f"build_micropython: {exc}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
