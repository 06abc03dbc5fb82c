"""Write a posterior's medians into the model's values, keeping the files' comments.

    .venv/bin/python tools/apply_posterior.py [--model src/fogwind/tension/models/thesis.toml]

Reads ``<model>_posterior.csv`` beside the model file and sets each key's posterior median
(4 significant digits) where the model keeps it: a key of the model's tables
(``plant.*``, ``controller.*``, ``noise.*``, ``sensors.*``, ``disturbances.*``) in the model
file; a ``profile.*`` key in every shipped conditions file that sets it and runs this model.
Edits go through tomlkit, so comments, order and layout stay; a key the file does not
already hold is an error (the tool changes values, never the model's shape).
"""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
DEFAULT_MODEL = ROOT / "src" / "fogwind" / "tension" / "models" / "thesis.toml"
CONDITIONS_DIR = DEFAULT_MODEL.parent.parent / "conditions"


def _set(doc, key: str, value: float, source: Path) -> None:
    parts = key.split(".")
    node = doc
    for part in parts[:-1]:
        if part not in node:
            raise KeyError(f"{source}: {key}: no table {part!r} holds it")
        node = node[part]
    if parts[-1] not in node:
        raise KeyError(f"{source}: {key}: the file has no such key (the tool changes values only)")
    node[parts[-1]] = value


def rounded(value: float, digits: int = 4) -> float:
    """``value`` to ``digits`` significant digits (as the model file writes its values)."""
    return float(f"{value:.{digits}g}")


def apply(model_file: Path, posterior=None, conditions_dir: Path | None = None,
          extra: dict[str, float] | None = None) -> list[Path]:
    """Set the posterior medians in ``model_file`` and the conditions files (see the module
    docstring); returns the files changed. ``posterior``: the draws (default: the file beside
    the model); ``extra``: model keys set too (e.g. a gain commissioned at the medians)."""
    import tomlkit

    from fogwind.tension.uncertainty import load_posterior

    model_file = Path(model_file)
    post = posterior if posterior is not None else load_posterior(model_file)
    if post is None:
        raise FileNotFoundError(f"{model_file}: no posterior beside it")
    med = {k: rounded(v) for k, v in {**post.median(), **(extra or {})}.items()}
    model_keys = {k: v for k, v in med.items() if not k.startswith("profile.")}
    profile_keys = {k: v for k, v in med.items() if k.startswith("profile.")}
    changed = []
    doc = tomlkit.parse(model_file.read_text(encoding="utf-8"))
    for k, v in model_keys.items():
        _set(doc, k, v, model_file)
    model_file.write_text(tomlkit.dumps(doc), encoding="utf-8")
    changed.append(model_file)
    if profile_keys:
        folder = Path(conditions_dir) if conditions_dir is not None else model_file.parent.parent / "conditions"
        for cond in sorted(folder.glob("*.toml")):
            cdoc = tomlkit.parse(cond.read_text(encoding="utf-8"))
            if cdoc.get("model", "thesis") != model_file.stem:
                continue
            hit = False
            for k, v in profile_keys.items():
                if k.split(".", 1)[1] in cdoc.get("profile", {}):
                    _set(cdoc, k, v, cond)
                    hit = True
            if hit:
                cond.write_text(tomlkit.dumps(cdoc), encoding="utf-8")
                changed.append(cond)
    return changed


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--model", type=Path, default=DEFAULT_MODEL)
    args = ap.parse_args()
    try:
        for path in apply(args.model):
            print(path)
    except (KeyError, FileNotFoundError) as exc:
        print(str(exc).strip("'\""), file=sys.stderr)
        raise SystemExit(2) from None


if __name__ == "__main__":
    main()
