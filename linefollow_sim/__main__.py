"""``python -m linefollow_sim``: the same entry point as the ``linefollow-sim`` script."""

from linefollow_sim.cli import entry

if __name__ == "__main__":
    entry()
