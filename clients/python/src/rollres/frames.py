"""Time histories of rollres results as pandas DataFrames (the ``pandas`` extra).

pandas is imported only when a frame is asked for, so the rest of the package runs on the
standard library alone.
"""
from __future__ import annotations

from typing import Any, Dict, List, Mapping, Optional

# Where each analysis keeps its time history (or table of records), in order of preference.
_MEMBERS = ("series", "points", "history", "estimates")


def _pandas() -> Any:
    try:
        import pandas  # noqa: PLC0415 (optional dependency)
    except ImportError as e:  # pragma: no cover - depends on the machine
        raise ImportError(
            "rollres.frame needs pandas: install the extra (pip install 'rollres[pandas]') "
            "or Debian's python3-pandas"
        ) from e
    return pandas


def columns(result: Mapping[str, Any], member: Optional[str] = None) -> Dict[str, List[Any]]:
    """The time history of a result as columns of equal length, without pandas.

    Args:
        result: an analysis result (a ``dict`` from :class:`rollres.Client`).
        member: the member to read (``series``, ``points``, ``history``, ``estimates``, or
            a JSON Pointer such as ``/correction/deflection``); by default the first of
            those the result has.

    A member that is an object of equal-length arrays (``series``) gives those arrays (its
    nested objects and arrays of other lengths are left out); a member that is an array of
    records (``points``) gives one column per key.
    """
    data = _member(result, member)
    if isinstance(data, list):
        keys: List[str] = []
        for rec in data:
            if isinstance(rec, dict):
                keys += [k for k, v in rec.items() if k not in keys and not isinstance(v, (dict, list))]
        return {k: [rec.get(k) if isinstance(rec, dict) else None for rec in data] for k in keys}
    if isinstance(data, dict):
        lengths: Dict[int, int] = {}
        for v in data.values():
            if isinstance(v, list):
                lengths[len(v)] = lengths.get(len(v), 0) + 1
        if not lengths:
            raise ValueError("the member holds no arrays")
        n = max(lengths, key=lambda k: (lengths[k], k))
        return {k: v for k, v in data.items() if isinstance(v, list) and len(v) == n
                and not any(isinstance(x, (dict, list)) for x in v)}
    raise ValueError("the member is neither a table nor a list of records")


def frame(result: Mapping[str, Any], member: Optional[str] = None, *, index: Optional[str] = "time_s") -> Any:
    """The time history of a result as a ``pandas.DataFrame``.

    Args:
        result, member: as in :func:`columns`.
        index: the column to index by when present (``time_s`` by default; ``None`` keeps
            a range index).

    Example::

        df = rollres.frame(client.motion(case))
        df["alpha_t_deg"].max()
    """
    pd = _pandas()
    df = pd.DataFrame(columns(result, member))
    if index and index in df.columns:
        df = df.set_index(index)
    return df


def _member(result: Mapping[str, Any], member: Optional[str]) -> Any:
    if member is None:
        for m in _MEMBERS:
            if m in result:
                return result[m]
        raise KeyError(f"the result has none of {', '.join(_MEMBERS)}; name the member")
    if member.startswith("/"):
        node: Any = result
        for part in member.strip("/").split("/"):
            part = part.replace("~1", "/").replace("~0", "~")
            node = node[int(part)] if isinstance(node, list) else node[part]
        return node
    return result[member]
