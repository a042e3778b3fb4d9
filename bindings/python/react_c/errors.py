"""The exception every failing library call raises."""
from __future__ import annotations


class ReactCError(Exception):
    """A react_c call returned a negative result code.

    Attributes:
        code: the RC_ERR_* value (negative int).
        name: its name from rc_result_string(), e.g. "RC_ERR_INVALID_HANDLE".
        message: rc_last_error() right after the call: what was wrong.
        function: the C function that failed ("" if not known).
    """

    def __init__(self, code: int, name: str, message: str, function: str = "") -> None:
        self.code = code
        self.name = name
        self.message = message
        self.function = function
        super().__init__(code, name, message)

    def __str__(self) -> str:
        where = f"{self.function}: " if self.function and not self.message.startswith(self.function) else ""
        return f"{self.name} ({self.code}): {where}{self.message}"
