"""Exceptions raised by the rollres client.

Every error reply of the service is an RFC 9457 ``application/problem+json`` document; the
client raises it as a :class:`ProblemError` (or a subclass chosen by its status) carrying
every member of the document, including the JSON Pointers of the offending fields.
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Dict, List, Optional


@dataclass(frozen=True)
class FieldError:
    """One offending field of a request: a JSON Pointer into it and a sentence."""

    pointer: str
    detail: str


class RollresError(Exception):
    """Base class of every exception this package raises."""


class TransportError(RollresError):
    """The service could not be reached, or answered with something that is not HTTP+JSON."""


class ProblemError(RollresError):
    """An error reply of the service (problem+json).

    Attributes:
        status: the HTTP status (also the document's ``status``).
        type: the problem type URI, e.g. ``https://rollres.dev/problems/invalid-case``.
        title: the problem type's short title.
        detail: the sentence describing this occurrence.
        errors: the offending fields, each a :class:`FieldError` with its JSON Pointer.
        retry_after: seconds from a ``Retry-After`` header (429, 503), else ``None``.
        problem: the whole document as the service sent it.
    """

    def __init__(self, status: int, problem: Dict[str, Any], retry_after: Optional[float] = None):
        self.status = status
        self.problem = problem
        self.type: str = str(problem.get("type", "about:blank"))
        self.title: str = str(problem.get("title", ""))
        self.detail: str = str(problem.get("detail", ""))
        self.errors: List[FieldError] = [
            FieldError(str(e.get("pointer", "")), str(e.get("detail", "")))
            for e in problem.get("errors", []) or []
            if isinstance(e, dict)
        ]
        self.retry_after = retry_after
        super().__init__(self._message())

    @property
    def pointers(self) -> List[str]:
        """The JSON Pointers of the offending fields, in the service's order."""
        return [e.pointer for e in self.errors]

    def _message(self) -> str:
        text = f"{self.status} {self.title}: {self.detail}".strip()
        for e in self.errors[:10]:
            text += f"\n  {e.pointer or '/'}: {e.detail}"
        if len(self.errors) > 10:
            text += f"\n  ... and {len(self.errors) - 10} more"
        return text


class InvalidRequest(ProblemError):
    """400, 413, 415 or 422: the request is malformed, too large, or not a valid case."""


class Unauthorized(ProblemError):
    """401 or 403: the bearer token is missing or wrong."""


class NotFound(ProblemError):
    """404: no such job, example or route."""


class NotAcceptable(ProblemError):
    """406: no representation (Accept, Accept-Units) the service can give."""


class JobNotFinished(ProblemError):
    """409: the job has no result yet."""


class Busy(ProblemError):
    """429 or 503: the queue is full, the service is not ready, or a synchronous run ran
    past its wall-clock limit. ``retry_after`` says when to try again, when the service
    said."""


class JobFailed(ProblemError):
    """A job that ended ``failed``: its error, as the service stored it."""


def problem_class(status: int) -> type:
    """The :class:`ProblemError` subclass for an HTTP status."""
    if status in (401, 403):
        return Unauthorized
    if status == 404:
        return NotFound
    if status == 406:
        return NotAcceptable
    if status == 409:
        return JobNotFinished
    if status in (429, 503):
        return Busy
    if 400 <= status < 500:
        return InvalidRequest
    return ProblemError


class JobTimeout(RollresError):
    """:meth:`rollres.Client.wait` gave up before the job finished (the job goes on)."""

    def __init__(self, job_id: str, waited_s: float):
        self.job_id = job_id
        self.waited_s = waited_s
        super().__init__(f"job {job_id} did not finish within {waited_s:.1f} s")
