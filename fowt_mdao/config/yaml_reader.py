"""Strict YAML reading: UTF-8 only, no duplicate keys, finite numbers only; every failure an InputError."""

import math
from pathlib import Path
from typing import Any

import yaml

from fowt_mdao.config.errors import InputError


class _DuplicateKey(yaml.YAMLError):
    def __init__(self, key: Any, first: int, second: int):
        super().__init__(f"duplicate key {key!r}")
        self.key, self.first, self.second = key, first, second


_SAFE = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml's parser when PyYAML was built with it


class _StrictLoader(_SAFE):
    """SafeLoader (libyaml's when available) that refuses a key written twice in one mapping.

    PyYAML keeps the last of two equal keys silently.
    """

    def construct_mapping(self, node, deep=False):
        seen: dict[Any, int] = {}
        for key_node, _ in node.value:
            key = self.construct_object(key_node, deep=True)
            line = key_node.start_mark.line + 1
            if key in seen:
                raise _DuplicateKey(key, seen[key], line)
            seen[key] = line
        return super().construct_mapping(node, deep=deep)


def _first_non_finite(data: Any, path: str = "") -> tuple[str, float] | None:
    """Key path and value of the first NaN or infinite number in a loaded document, if any."""
    if isinstance(data, float) and not math.isfinite(data):
        return path, data
    if isinstance(data, dict):
        items = ((f"{path}.{k}" if path else str(k), v) for k, v in data.items())
    elif isinstance(data, list):
        items = ((f"{path}[{i}]", v) for i, v in enumerate(data))
    else:
        return None
    for key, value in items:
        found = _first_non_finite(value, key)
        if found is not None:
            return found
    return None


def read_yaml(path: Path) -> Any:
    """The document of a YAML file, or an :class:`InputError` naming the file, key, value and what is allowed."""
    try:
        raw = path.read_bytes()
    except OSError as exc:
        raise InputError(path, "", str(path), f"cannot read the file ({exc.strerror})") from None
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        line = raw[: exc.start].count(b"\n") + 1
        raise InputError(
            path, "", f"byte 0x{raw[exc.start]:02x} on line {line}", "the file must be UTF-8 encoded text"
        ) from None
    try:
        data = yaml.load(text, Loader=_StrictLoader)  # a safe loader: no arbitrary objects
    except _DuplicateKey as exc:
        raise InputError(
            path, str(exc.key), exc.key, f"key written twice (lines {exc.first} and {exc.second}); keep one"
        ) from None
    except yaml.YAMLError as exc:
        mark = getattr(exc, "problem_mark", None)
        where = f"line {mark.line + 1}, column {mark.column + 1}" if mark else "unknown position"
        raise InputError(path, "", "<yaml>", f"not valid YAML ({where}: {getattr(exc, 'problem', exc)})") from None
    bad = _first_non_finite(data)
    if bad is not None:
        raise InputError(path, bad[0], bad[1], "must be a finite number")
    return data
