"""A firmware's report checked at the wall: the good one passes as it is; a bad value is
named by its path (the fast check builds no names; the naming pass runs on a failure)."""

from __future__ import annotations

import math

import pytest

from linefollow_sim.sim.link.payload import MAX_ABS, MAX_DEPTH, WallError, report_value


def test_a_good_report_comes_back_as_it_is() -> None:
    report = {"a": [1, 2.5, {"b": None, "c": True}], "d": (3, "x"), "e": -MAX_ABS}
    assert report_value(report) is report
    assert report_value(None) == {}


@pytest.mark.parametrize(
    ("report", "named"),
    [
        ({"a": [1, {"b": math.nan}]}, "report().a[1].b = nan"),
        ({"a": {"b": [0, 2 * MAX_ABS]}}, "report().a.b[1] = 2000000000000000.0"),
        ({"a": [{1: 2}]}, "report().a[0]: key 1 is not a string"),
        ({"a": {"b": object()}}, "report().a.b: object is not JSON data"),
        ({"a": {"b": math.inf}}, "report().a.b = inf"),
    ],
)
def test_a_bad_value_is_named_by_its_path(report: dict, named: str) -> None:
    with pytest.raises(WallError) as err:
        report_value(report)
    assert str(err.value).startswith(named), str(err.value)


def test_nesting_past_the_bound_is_refused() -> None:
    deep: list = []
    inner = deep
    for _ in range(MAX_DEPTH + 1):
        inner.append([])
        inner = inner[0]
    with pytest.raises(WallError, match="nested deeper"):
        report_value({"a": deep})
    shallow: list = []
    inner = shallow
    for _ in range(MAX_DEPTH - 2):
        inner.append([])
        inner = inner[0]
    assert report_value({"a": shallow})["a"] is shallow
