"""rollres: a Python client for the rollres roll resonance and roll lock-in service.

    import rollres
    client = rollres.Client("http://127.0.0.1:8080")
    case = client.example("aerobee150")
    result = client.motion(case)                  # a dict, as openapi.yaml describes it
    df = rollres.frame(result)                    # its time histories (pandas extra)

Standard library only; ``rollres.frame`` needs pandas (the ``pandas`` extra).
"""
from .client import ANALYSES, Client, Job, Response
from .errors import (
    Busy,
    FieldError,
    InvalidRequest,
    JobFailed,
    JobNotFinished,
    JobTimeout,
    NotAcceptable,
    NotFound,
    ProblemError,
    RollresError,
    TransportError,
    Unauthorized,
)
from .frames import columns, frame

__version__ = "0.1.0"

__all__ = [
    "ANALYSES",
    "Busy",
    "Client",
    "FieldError",
    "InvalidRequest",
    "Job",
    "JobFailed",
    "JobNotFinished",
    "JobTimeout",
    "NotAcceptable",
    "NotFound",
    "ProblemError",
    "Response",
    "RollresError",
    "TransportError",
    "Unauthorized",
    "columns",
    "frame",
]
