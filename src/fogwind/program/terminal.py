"""The operator at the terminal: confirms steps in single mode, at pauses and at ``pause``.

Answers (one line each): Enter takes the default shown; ``s`` runs this one command
and asks again (single mode); ``c`` runs on automatically; ``r LINE`` runs
automatically up to LINE (``FILE:LINE`` for a line in a sublist file); ``a`` aborts
(the machine goes to its safe state); ``?`` shows this help. End of input aborts.
"""

from __future__ import annotations

from contextlib import nullcontext
from typing import Callable, ContextManager

from fogwind.program.checker import Step

HELP = ("Enter: default   s: run this command, then ask again   c: continue automatically\n"
        "r LINE: run to line   a: abort (safe stop)   ?: this help")

_CHOICES = {"s": "step", "step": "step", "c": "continue", "continue": "continue", "a": "abort", "abort": "abort"}


class TerminalOperator:
    """Reads answers with ``read`` (default :func:`input`) and writes with ``write``.

    ``hold`` is a context manager factory wrapped around each question (the CLI uses
    it to stop its live progress bar while the operator answers).
    """

    def __init__(self, read: Callable[[str], str] = input, write: Callable[[str], None] = print,
                 hold: Callable[[], ContextManager] = nullcontext):
        self.read = read
        self.write = write
        self.hold = hold

    def ask(self, step: Step, reason: str, default: str) -> str:
        """Ask at the terminal what to do at ``step`` (see :meth:`Operator.ask`)."""
        with self.hold():
            return self._ask(step, reason, default)

    def _ask(self, step: Step, reason: str, default: str) -> str:
        via = f"  (via {', '.join(str(p) for p in step.stack)})" if step.stack else ""
        self.write(f"[{reason}] {step.pos}: {step.text}{via}")
        key = {"step": "s", "continue": "c"}.get(default, "s")
        while True:
            try:
                answer = self.read(f"[s]tep [c]ontinue [r LINE] [a]bort [?] (Enter={key}) > ").strip()
            except EOFError:
                return "abort"
            if not answer:
                return default
            if answer in _CHOICES:
                return _CHOICES[answer]
            word, _, rest = answer.partition(" ")
            if word in ("r", "run") and rest.strip():
                line = rest.strip()
                if line.rpartition(":")[2].isdigit():
                    return "run_to:" + line
            self.write(HELP)

    def tell(self, text: str) -> None:
        """Print a program message."""
        with self.hold():
            self.write(f"message: {text}")
