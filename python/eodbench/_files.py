"""Reading eodbench's files: the error every reader raises, and typed access to JSON fields."""

import json
import math
import pathlib


class FormatError(ValueError):
    """A file that is not what eodbench writes: one line naming the file and the field.

    For example ``tables.json: experiments.exp1.pid.joints[0].rmse: expected a number or null,
    got "x"``. A missing or unreadable file is a FormatError too (its message names the file).
    """


def load_json(path, what):
    """The JSON document at `path` (a str or a path), an object; `what` names it in errors."""
    path = pathlib.Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except OSError as error:
        raise FormatError(f"{path}: cannot read {what}: {error.strerror or error}") from None
    except UnicodeDecodeError as error:
        raise FormatError(f"{path}: not UTF-8 text ({error.reason} at byte {error.start})") from None
    try:
        document = json.loads(text)
    except json.JSONDecodeError as error:
        raise FormatError(f"{path}: not JSON: {error.msg} at line {error.lineno}, column "
                          f"{error.colno}") from None
    if not isinstance(document, dict):
        raise FormatError(f"{path}: expected a JSON object, got {_kind(document)}")
    return document


def _kind(value):
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "a boolean"
    if isinstance(value, (int, float)):
        return "a number"
    if isinstance(value, str):
        return f'"{value}"' if len(value) <= 40 else "a string"
    if isinstance(value, list):
        return "an array"
    return "an object"


class Fields:
    """Typed access to one JSON file's fields, each error naming the file and the field's path."""

    def __init__(self, path):
        self.file = pathlib.Path(path)

    def fail(self, where, expected, value):
        raise FormatError(f"{self.file}: {where}: expected {expected}, got {_kind(value)}")

    def get(self, obj, key, where, optional=False):
        """obj[key]; a missing key is an error unless `optional` (then None)."""
        if not isinstance(obj, dict):
            self.fail(where, "an object", obj)
        if key not in obj:
            if optional:
                return None
            raise FormatError(f"{self.file}: {_join(where, key)}: missing")
        return obj[key]

    def object(self, obj, key, where, optional=False):
        value = self.get(obj, key, where, optional)
        if value is None and optional:
            return None
        if not isinstance(value, dict):
            self.fail(_join(where, key), "an object", value)
        return value

    def array(self, obj, key, where, optional=False):
        value = self.get(obj, key, where, optional)
        if value is None and optional:
            return None
        if not isinstance(value, list):
            self.fail(_join(where, key), "an array", value)
        return value

    def text(self, obj, key, where, optional=False):
        value = self.get(obj, key, where, optional)
        if value is None and optional:
            return None
        if not isinstance(value, str):
            self.fail(_join(where, key), "a string", value)
        return value

    def number(self, value, where, nullable=False):
        """`value` as a float (null as NaN when `nullable`)."""
        if value is None and nullable:
            return math.nan
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            self.fail(where, "a number or null" if nullable else "a number", value)
        return float(value)

    def metric_units(self, document):
        """{metric key: unit} from the file's "metrics" map, or None when it has none."""
        metrics = self.object(document, "metrics", "", optional=True)
        if metrics is None:
            return None
        units = {}
        for key, entry in metrics.items():
            units[key] = self.text(entry, "unit", f"metrics.{key}")
        return units


def _join(where, key):
    return f"{where}.{key}" if where else str(key)
