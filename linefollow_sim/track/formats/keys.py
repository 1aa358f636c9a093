"""Unknown keys of a track file, named with the known key each one most likely misspells."""

from __future__ import annotations

import difflib
from collections.abc import Iterable


def unknown_keys_text(unknown: Iterable[str], known: Iterable[str]) -> str:
    """``gaol (did you mean 'goal'?), colour``: each unknown key, with the closest known
    key when one is close (difflib's ratio 0.6 or more: a typo, a letter swapped)."""
    choices = sorted(set(known))
    parts = []
    for key in unknown:
        near = difflib.get_close_matches(key, choices, n=1, cutoff=0.6)
        parts.append(f"{key} (did you mean '{near[0]}'?)" if near else key)
    return ", ".join(parts)
