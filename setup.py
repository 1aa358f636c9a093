"""Build the optional compiled tick core (linefollow_sim/robot/_tickcore.c).

Everything else is in pyproject.toml. Where no C compiler works, the build says so and
the package installs without the extension: the world then runs its pure-Python
reference path (``linefollow-sim --version`` says which core is in use).
"""

import compileall
from pathlib import Path

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext


class OptionalBuildExt(build_ext):
    """Compile with IEEE-exact flags; a failed build leaves the pure-Python path."""

    def build_extension(self, ext: Extension) -> None:
        if self.compiler.compiler_type == "msvc":
            ext.extra_compile_args = ["/fp:precise"]
        else:
            # No fused multiply-add: the C core must round exactly as CPython does.
            ext.extra_compile_args = ["-O2", "-ffp-contract=off", "-fno-fast-math"]
        try:
            super().build_extension(ext)
        except Exception as exc:  # no compiler, no headers: fall back, and say so
            print(f"linefollow-sim: compiled tick core not built ({exc}); using pure Python")

    def run(self) -> None:
        try:
            super().run()
        except Exception as exc:
            print(f"linefollow-sim: compiled tick core not built ({exc}); using pure Python")
        if self.inplace:
            # An editable install runs the source tree: its bytecode compiled now, not by
            # the first run (a wheel's is compiled by pip as it installs it).
            compileall.compile_dir(str(Path(__file__).parent / "linefollow_sim"), quiet=1)


setup(
    ext_modules=[
        Extension(
            "linefollow_sim.robot._tickcore",
            ["linefollow_sim/robot/_tickcore.c"],
            optional=True,
        )
    ],
    cmdclass={"build_ext": OptionalBuildExt},
)
