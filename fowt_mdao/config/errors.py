"""The one error type for invalid input files (CLI exit code 2)."""

from typing import Any


class InputError(ValueError):
    """Invalid input: names the file, the key path, the offending value and what is allowed."""

    def __init__(self, file: str, key: str, value: Any, allowed: str):
        self.file, self.key, self.value, self.allowed = str(file), key, value, allowed
        shown = _short(value)
        key_text = key if key.isprintable() else key.encode("unicode_escape").decode("ascii")  # one line
        super().__init__(f"{self.file}: {key_text or '<document>'} = {shown}: {allowed}")


def _short(value: Any, limit: int = 80) -> str:
    text = repr(value)
    return text if len(text) <= limit else text[: limit - 3] + "..."
