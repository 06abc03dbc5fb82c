"""A run's events on its continuous timeline: what the machine went through, in order.

A run resumed from a checkpoint (``fogwind wind --resume``) winds again the stretch between
that checkpoint and the fault or kill that broke it off; the events of that abandoned
stretch stay in ``events.jsonl`` but are not part of the timeline.
"""

from __future__ import annotations


def is_resume_break(event: dict) -> bool:
    """A ``program.resume`` written by ``--resume`` (it names the checkpoint), not the
    interpreter's resume after an operator's pause (same kind, no checkpoint)."""
    return event.get("kind") == "program.resume" and "checkpoint" in event


def timeline(events: list[dict]) -> list[dict]:
    """The events of the run as the machine went through them, in order.

    A ``program.resume`` event (written when ``fogwind wind --resume`` goes on from a
    checkpoint) drops the events after that checkpoint's ``program.checkpoint`` event
    (the stretch between the checkpoint and the fault or kill, which the resumed run
    winds again) and is kept itself.
    """
    out: list[dict] = []
    for e in events:
        if is_resume_break(e):
            marks = [i for i, x in enumerate(out) if x.get("kind") == "program.checkpoint" and x.get("seq") == e["seq"]]
            if marks:
                del out[marks[-1] + 1:]
        out.append(e)
    return out
