"""``python -m linefollow_sim`` and the ``linefollow-sim`` script: the process's set-up,
then the command line (:func:`linefollow_sim.cli.entry`)."""

import os


def main() -> None:
    """The ``linefollow-sim`` script.

    Before numpy's first import (the command line's modules import it): numpy's OpenBLAS
    starts a thread per core that spins for about 0.1 s after start-up and after each call,
    on the core a run's blur, or a batch's other worker, needs; the simulator does no
    linear algebra large enough to share out. A value already set is kept.
    """
    os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")
    from linefollow_sim.cli import entry

    entry()


if __name__ == "__main__":
    main()
