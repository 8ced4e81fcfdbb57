"""The figures the docs quote are the code's.

Every table headed `| constant | value | where |` in docs/*.md, README.md and models/onnx/README.md
is checked row by row: each value (several separated by `;`) against its `where`,
`path:name` with `**` for any folders (another engineer may move a file; the glob must find exactly
one). `name` is a Python attribute path (`FeatureConfig.ring_k`, `DEFAULTS.joint.conv`,
`stages[1].lr`), a TypeScript `const`, or else literal text whose following number is the value
(`o.step ??` -> 0.3). A `where` entry without a path takes the one before it. Also checked: the
parameter counts of docs/TRAINING.md's network table, and models/onnx/README.md's list of which
recipe trained each committed file against that file's metadata.
"""
from __future__ import annotations

import importlib
import json
import math
import re
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))
DOCS = sorted((ROOT / "docs").glob("*.md")) + [ROOT / "README.md", ROOT / "models" / "onnx" / "README.md"]
TRAINING = ROOT / "docs" / "TRAINING.md"
ONNX_README = ROOT / "models" / "onnx" / "README.md"
NONE = "–"  # a table cell saying "none"


# ---- reading the docs --------------------------------------------------------------------------

def cells(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip("|").split("|")]


def table(path: Path, header: list[str]):
    """-> [(line number, cells)] of every table in `path` whose header row is `header`."""
    rows, inside = [], False
    for n, line in enumerate(path.read_text().splitlines(), 1):
        if not line.startswith("|"):
            inside = False
        elif inside:
            if not set(line) <= set("|-: "):
                rows.append((n, cells(line)))
        elif [c.lower() for c in cells(line)] == header:
            inside = True
    return rows


def constant_entries():
    """-> [(doc, line, name, value text, file pattern, key)], one per value of every row."""
    out = []
    for doc in DOCS:
        for n, (name, value, where) in table(doc, ["constant", "value", "where"]):
            values = [v.strip() for v in value.split(";")]
            keys = [w.strip() for w in where.strip("`").split(";")]
            assert len(values) == len(keys), f"{doc.name}:{n}: {len(values)} values for {len(keys)} places"
            pattern = None
            for v, k in zip(values, keys):
                if ":" in k:
                    pattern, k = k.split(":", 1)
                assert pattern, f"{doc.name}:{n}: {k!r} names no file"
                out.append((doc, n, name, v, pattern, k.strip()))
    return out


NUMBER = r"[-+]?(?:\d[\d_]*\.?\d*|\.\d+)(?:[eE][-+]?\d+)?"


def parse_doc_value(text: str):
    """A table cell -> None, a bool, a number, a tuple of them, or the text."""
    t = text.strip().strip("`")
    if t in ("null", "None"):
        return None
    if t in ("true", "false"):
        return t == "true"
    if t.startswith("(") and t.endswith(")"):
        return tuple(parse_doc_value(x) for x in t[1:-1].split(",") if x.strip())
    plain = re.sub(r"(?<=\d),(?=\d{3}\b)", "", t)  # 3,000 -> 3000
    if re.fullmatch(NUMBER, plain):
        return float(plain)
    return t


# ---- reading the code --------------------------------------------------------------------------

def source(pattern: str) -> Path:
    found = [p for p in ROOT.glob(pattern) if "node_modules" not in p.parts]
    assert len(found) == 1, f"{pattern} matches {len(found)} files: {found}"
    return found[0]


def literal_after(text: str, key: str, where: str):
    """The number after each occurrence of `key` in text; they must agree."""
    found = re.findall(re.escape(key) + r"\s*(" + NUMBER + ")", text)
    assert found, f"{where}: no number after {key!r}"
    assert len(set(map(float, found))) == 1, f"{where}: {key!r} is followed by different numbers {found}"
    return float(found[0])


def ts_literal(expr: str):
    e = expr.strip()
    if e == "null":
        return None
    if e in ("true", "false"):
        return e == "true"
    if re.fullmatch(NUMBER, e):
        return float(e.replace("_", ""))
    if len(e) >= 2 and e[0] == e[-1] and e[0] in "'\"`":
        return e[1:-1]
    raise AssertionError(f"not a literal: {expr!r}")


def ts_value(path: Path, key: str):
    text = path.read_text()
    if not re.fullmatch(r"[A-Za-z_$][\w$]*", key):
        return literal_after(text, key, path.name)
    m = re.search(r"\bconst\s+" + re.escape(key) + r"\b\s*(?::[^=]+)?=\s*([^;\n]+);", text)
    assert m, f"{path.name}: no const {key}"
    return ts_literal(m.group(1))


def python_namespace(path: Path):
    """A module of a package is imported (relative imports work); a loose file (a recipe) is run."""
    rel = path.relative_to(ROOT).with_suffix("")
    if (path.parent / "__init__.py").exists():
        return vars(importlib.import_module(".".join(rel.parts)))
    scope: dict = {}
    exec(compile(path.read_text(), str(path), "exec"), scope)
    return scope


def python_value(path: Path, key: str):
    if not re.fullmatch(r"[A-Za-z_]\w*(?:\.[A-Za-z_]\w*|\[\d+\])*", key):
        return literal_after(path.read_text(), key, path.name)
    tokens = re.findall(r"[A-Za-z_]\w*|\[\d+\]", key)
    obj = python_namespace(path)[tokens[0]]
    for tok in tokens[1:]:
        if tok.startswith("["):
            obj = obj[int(tok[1:-1])]
        elif isinstance(obj, dict):
            obj = obj[tok]
        else:
            obj = getattr(obj, tok)
    return obj


def code_value(pattern: str, key: str):
    path = source(pattern)
    return python_value(path, key) if path.suffix == ".py" else ts_value(path, key)


def same(doc, code) -> bool:
    if doc is None or code is None:
        return doc is code
    if isinstance(doc, tuple):
        return isinstance(code, (tuple, list)) and len(doc) == len(code) and all(map(same, doc, code))
    if isinstance(doc, bool) or isinstance(code, bool):
        return doc is code if isinstance(doc, bool) and isinstance(code, bool) else False
    if isinstance(doc, float):
        return isinstance(code, (int, float)) and math.isclose(doc, code, rel_tol=1e-9, abs_tol=1e-15)
    return str(code) == doc


def check(value_text: str, pattern: str, key: str):
    """-> (doc value, code value, whether they agree)."""
    doc, code = parse_doc_value(value_text), code_value(pattern, key)
    return doc, code, same(doc, code)


# ---- tests -------------------------------------------------------------------------------------

ENTRIES = constant_entries()


@pytest.mark.parametrize("doc,line,name,value,pattern,key", ENTRIES,
                         ids=[f"{e[0].relative_to(ROOT)}:{e[1]}:{e[5]}" for e in ENTRIES])
def test_a_quoted_constant_is_the_code_s(doc, line, name, value, pattern, key):
    quoted, actual, ok = check(value, pattern, key)
    assert ok, (f"{doc.relative_to(ROOT)}:{line} ({name}) quotes {value!r}, but {pattern}:{key} is "
                f"{actual!r}: correct the doc (or the code)")


def test_the_constants_tables_are_there():
    per_doc = {}
    for doc, *_ in ENTRIES:
        per_doc[doc] = per_doc.get(doc, 0) + 1
    assert per_doc.get(TRAINING, 0) >= 40 and per_doc.get(ONNX_README, 0) >= 15, per_doc


def test_a_wrong_value_is_caught():
    # The checker itself: off by a little, of another kind, or a missing name all fail.
    assert check("10", "models/rignet/features.py", "FeatureConfig.ring_k")[2]
    assert not check("9", "models/rignet/features.py", "FeatureConfig.ring_k")[2]
    assert not check("(32, 64)", "models/rignet/model.py", "DEFAULTS.joint.conv")[2]
    assert not check("1.0001e-4", "models/recipes/joint.py", "stages[1].lr")[2]
    threshold = code_value("web/src/**/clusteringDefaults.ts", "DEFAULT_THRESHOLD")
    assert not check(repr(threshold * 2), "web/src/**/clusteringDefaults.ts", "DEFAULT_THRESHOLD")[2]
    assert not check("null", "web/src/**/clusteringDefaults.ts", "DEFAULT_THRESHOLD")[2]
    with pytest.raises(AssertionError):
        code_value("web/src/**/clusteringDefaults.ts", "NO_SUCH_CONSTANT")


def test_the_parameter_counts_in_training_md_are_the_networks():
    torch = pytest.importorskip("torch")  # noqa: F841
    from models.rignet.model import build, model_config
    rows = table(TRAINING, ["network", "predicts", "widths", "parameters",
                            "loss (the paper's, but for the coverage term)"])
    assert {r[0] for _, r in rows} == {"joint", "bone", "root", "skin"}
    for n, (net, _, _, params, _) in rows:
        count = sum(p.numel() for p in build(model_config(net)).parameters())
        assert params == f"{count / 1e6:.2f}M", f"TRAINING.md:{n}: {net} has {count} parameters, not {params}"


def test_the_onnx_readme_says_which_recipe_trained_each_file():
    onnx = pytest.importorskip("onnx")
    rows = {r[0].strip("`"): (n, r[2].strip("`")) for n, r in table(ONNX_README, ["file", "trained by", "recipe in the metadata"])}
    files = sorted((ROOT / "models" / "onnx").glob("*.onnx"))
    assert set(rows) == {p.name for p in files}, f"models/onnx/README.md lists {sorted(rows)}"
    for path in files:
        meta = {p.key: p.value for p in onnx.load(str(path), load_external_data=False).metadata_props}
        recipe = meta.get("recipe", "") or json.loads(meta["config"]).get("recipe") or NONE
        n, said = rows[path.name]
        assert said == recipe, (f"models/onnx/README.md:{n} says {path.name} was trained by {said!r}, its "
                                f"metadata names {recipe!r}: update that row (and its 'trained by')")
