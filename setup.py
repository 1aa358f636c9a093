"""Build the optional compiled parts: the tick core (linefollow_sim/robot/_tickcore.c) and
the controller's hot modules through mypyc (linefollow_sim/controller_build.py lists them).

Everything else is in pyproject.toml. Where no C compiler works (or, for the controller,
mypy's mypyc cannot build the modules), the build says so and the package installs
without that part: the pure-Python path runs (``linefollow-sim --version`` says which).
``LFS_PURE_CONTROLLER=1`` at install skips the controller's build.
"""

import compileall
import os
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

HERE = Path(__file__).parent
TICK_CORE = "linefollow_sim.robot._tickcore"
# No fused multiply-add, no fast math: compiled code must round exactly as CPython does.
IEEE_FLAGS = ["-ffp-contract=off", "-fno-fast-math"]


def controller_extensions() -> list:
    """mypyc's extensions for the controller's hot modules, or none (and why)."""
    if os.environ.get("LFS_PURE_CONTROLLER") == "1":
        return []
    names = []
    text = (HERE / "linefollow_sim" / "controller_build.py").read_text()
    listed = text[text.index("COMPILED_MODULES = (") :].split(")", 1)[0]
    for line in listed.splitlines()[1:]:
        name = line.strip().strip(",").strip('"')
        if name.startswith("linefollow_sim."):
            names.append(name)
    paths = [str(Path(*n.split(".")).with_suffix(".py")) for n in names]
    try:
        from mypyc.build import mypycify

        return mypycify(paths, opt_level="3", group_name="linefollow_sim_controller")
    # No mypy in the build, or it refuses the source (mypyc exits on a type error, e.g.
    # numpy's stubs missing from an isolated build: SystemExit): say so, install the rest.
    except (Exception, SystemExit) as exc:
        print(f"linefollow-sim: compiled controller not built ({exc!r}); using pure Python")
        return []


class OptionalBuildExt(build_ext):
    """Compile with IEEE-exact flags; a failed build leaves the pure-Python path."""

    def build_extension(self, ext: Extension) -> None:
        if self.compiler.compiler_type == "msvc":
            ext.extra_compile_args = [*(ext.extra_compile_args or []), "/fp:precise"]
        elif ext.name == TICK_CORE:
            ext.extra_compile_args = ["-O2", *IEEE_FLAGS]
        else:  # mypyc's own flags (its -O3 among them), made IEEE-exact
            ext.extra_compile_args = [*(ext.extra_compile_args or []), *IEEE_FLAGS]
        try:
            super().build_extension(ext)
        except Exception as exc:  # no compiler, no headers: fall back, and say so
            print(f"linefollow-sim: {ext.name} not built ({exc}); using pure Python")

    def run(self) -> None:
        try:
            super().run()
        except Exception as exc:
            print(f"linefollow-sim: compiled parts not built ({exc}); using pure Python")
        if self.inplace:
            # An editable install runs the source tree: its bytecode compiled now, not by
            # the first run (a wheel's is compiled by pip as it installs it).
            compileall.compile_dir(str(HERE / "linefollow_sim"), quiet=1)


setup(
    ext_modules=[
        Extension(TICK_CORE, ["linefollow_sim/robot/_tickcore.c"], optional=True),
        *controller_extensions(),
    ],
    cmdclass={"build_ext": OptionalBuildExt},
)
