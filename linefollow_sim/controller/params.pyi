# Type stub for params.py: its classes are plain Python (MicroPython has no typing module);
# here a type checker learns that replace() and from_dict() return the same class.
from typing import Any, Self

class Param:
    name: str
    default: Any
    unit: str
    doc: str
    lo: float | None
    hi: float | None
    choices: tuple[Any, ...] | None
    lo_open: bool
    hi_open: bool
    cls: type[Params] | None
    def __init__(
        self,
        name: str,
        default: Any = None,
        unit: str = "",
        doc: str = "",
        lo: float | None = None,
        hi: float | None = None,
        choices: tuple[Any, ...] | None = None,
        lo_open: bool = False,
        hi_open: bool = False,
        cls: type[Params] | None = None,
    ) -> None: ...
    def kind(self) -> str: ...
    def fresh_default(self) -> Any: ...
    def bounds_text(self) -> str: ...
    def check(self, value: Any) -> Any: ...

class Params:
    FIELDS: tuple[Param, ...]
    def __init__(self, **values: Any) -> None: ...
    def validate(self) -> None: ...
    def values(self) -> dict[str, Any]: ...
    def replace(self, **changes: Any) -> Self: ...
    def as_dict(self) -> dict[str, Any]: ...
    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> Self: ...
    @classmethod
    def field(cls, name: str) -> Param: ...
