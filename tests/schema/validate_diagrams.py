#!/usr/bin/python3
"""Checks the diagram schema that `tandem schema` prints (JSON Schema draft 2020-12):

- it is a valid draft 2020-12 schema;
- every diagram under diagrams/ (recursively, *.yaml) validates against it (a file with a
  top-level `study:` is a parameter study for `tandem sweep`, not a diagram, and is skipped);
- for every built-in block type, a block with just its required parameters validates, and one
  with an unknown parameter does not;
- hand-written diagrams that are right validate, and deliberately wrong ones (unknown
  parameter, wrong type, bad wire, ...) fail at the expected place.

Usage: /usr/bin/python3 validate_diagrams.py TANDEM SOURCE_DIR

Needs Debian's python3-jsonschema and python3-yaml (tools/install-dependencies.sh installs
them); /usr/bin/python3 is the interpreter that has them.
"""

import json
import pathlib
import re
import subprocess
import sys

try:
    import jsonschema
    import yaml
except ImportError as error:
    sys.exit(f"{error}: this test needs Debian's python3-jsonschema and python3-yaml "
             f"(tools/install-dependencies.sh) and must run with /usr/bin/python3")


class Yaml12Loader(yaml.SafeLoader):
    """PyYAML's safe loader with the YAML 1.2 core schema, which yaml-cpp (tandem) and
    yaml-language-server (editors) use: `1e-3` is a number, `yes`, `on` and `2026-01-01`
    are strings, `012` is twelve."""


_CORE = {"tag:yaml.org,2002:bool", "tag:yaml.org,2002:int", "tag:yaml.org,2002:float",
         "tag:yaml.org,2002:timestamp"}
Yaml12Loader.yaml_implicit_resolvers = {
    first: [(tag, regexp) for tag, regexp in resolvers if tag not in _CORE]
    for first, resolvers in yaml.SafeLoader.yaml_implicit_resolvers.items()}
Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:bool", re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
    list("tTfF"))
Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:int", re.compile(r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$"),
    list("-+0123456789"))
Yaml12Loader.add_implicit_resolver(
    "tag:yaml.org,2002:float",
    re.compile(r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
               r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$"),
    list("-+.0123456789"))


def _int(loader, node):
    text = loader.construct_scalar(node)
    if text.startswith(("0o", "0x")):
        return int(text, 0)
    return int(text, 10)


def _float(loader, node):
    text = loader.construct_scalar(node).lower()
    if text.endswith(".inf"):
        return float("-inf") if text.startswith("-") else float("inf")
    return float("nan") if text == ".nan" else float(text)


Yaml12Loader.add_constructor("tag:yaml.org,2002:bool",
                             lambda loader, node: loader.construct_scalar(node).lower() == "true")
Yaml12Loader.add_constructor("tag:yaml.org,2002:int", _int)
Yaml12Loader.add_constructor("tag:yaml.org,2002:float", _float)


def load(text):
    return yaml.load(text, Loader=Yaml12Loader)


def where(error):
    return "/" + "/".join(str(part) for part in error.absolute_path)


# Diagrams that must validate: (what, YAML).
RIGHT = [
    ("parameter expressions", """
parameters: {m: 2.0, k: 8, wn: sqrt($k/$m)}
blocks:
  g: {type: gain, k: 1/$m}
  l: {type: low_pass, cutoff: $wn/(2*pi)}
  i: {type: integrator, x0: [$m, 2*$m, pi]}
"""),
    ("parameter references, also inside lists and rows", """
parameters: {k: 2.0, row: [1, 2], x: 0.5}
blocks:
  g: {type: gain, k: $k}
  m: {type: gain, k: [$row, [3, 4]]}
  i: {type: integrator, x0: [$x, 1.0e-3, 1e-3]}
  s: {type: step, time: $x, period: 1e-3}
"""),
    ("every top-level section", """
name: all
rate: 500
duration: 0
solver: {method: arkode-erk, order: 8, substeps: 2, rtol: 1.0e-6, atol: 1e-9, max_steps: 10}
parameters: {a: 1, b: [1, 2], c: {nested: map}, d: text}
blocks:
  u: {type: constant, value: [1, 2]}
  y: {type: gain, k: 2}
wires: ["u.y -> y.u", "  u.y->y.u  "]
log: {file: out.csv, signals: [y.y, role.sharing.robot]}
"""),
    ("a subsystem block passes any other keys to the included diagram", """
blocks:
  role: {type: subsystem, file: effort_role.yaml, condition: 2, grasp_human: [0, 0.9],
         anything: {goes: here}}
"""),
    ("a diagram used as a subsystem", """
blocks:
  a: {type: gain, k: 1}
  b: {type: gain, k: 1}
inputs: {u: a.u, both: [a.u, b.u]}
outputs: {y: a.y}
"""),
    ("a diagram that loads plugins may use types the registry does not know", """
plugins: [libmy_blocks.so]
blocks:
  p: {type: my_plugin_block, whatever: 1}
  g: {type: gain, k: 1}
"""),
    ("a variant", """
extends: base.yaml
name: variant
duration: 5
solver: {method: cvode-bdf}
parameters: {k: 3}
log: {signals: [x.y]}
"""),
    ("a variant that changes the blocks and wires", """
extends: base.yaml
remove: [force, "x.y -> spring.u"]
blocks:
  target: {type: step, time: 1, after: 0.1}
  damper: {k: 40}
wires:
  - target.y -> accel.u1
replace_wires:
  - v.y -> spring.u
"""),
]

# Diagrams that must fail: (what, where the error is, YAML).
WRONG = [
    ("unknown parameter", "/blocks/g", "blocks: {g: {type: gain, k: 1, kk: 2}}"),
    ("missing required parameter", "/blocks/g", "blocks: {g: {type: gain}}"),
    ("number parameter given a word", "/blocks/g/k", "blocks: {g: {type: gain, k: two}}"),
    ("vector element not a number", "/blocks/i/x0",
     "blocks: {i: {type: integrator, x0: [1, a]}}"),
    ("matrix with rows of rows", "/blocks/g/k", "blocks: {g: {type: gain, k: [[[1]]]}}"),
    ("integer parameter given a fraction", "/blocks/s/inputs",
     "blocks: {s: {type: multiport_switch, index: 0, inputs: 2.5}}"),
    ("string parameter given a list", "/blocks/s/signs", "blocks: {s: {type: sum, signs: [a, b]}}"),
    ("malformed reference", "/blocks/g/k", "blocks: {g: {type: gain, k: $1k}}"),
    ("period not positive", "/blocks/g/period", "blocks: {g: {type: gain, k: 1, period: 0}}"),
    ("unknown block type", "/blocks/g/type", "blocks: {g: {type: gian, k: 1}}"),
    ("block without type", "/blocks/g", "blocks: {g: {k: 1}}"),
    ("block name not an identifier", "/blocks", "blocks: {my-gain: {type: gain, k: 1}}"),
    ("wire with the wrong arrow", "/wires/0",
     "blocks: {g: {type: gain, k: 1}}\nwires: [g.y => g.u]"),
    ("wire without a port", "/wires/0", "blocks: {g: {type: gain, k: 1}}\nwires: [g -> g.u]"),
    ("log signal without a port", "/log/signals/0",
     "blocks: {g: {type: gain, k: 1}}\nlog: {signals: [g]}"),
    ("unknown log setting", "/log", "blocks: {g: {type: gain, k: 1}}\nlog: {files: a.csv}"),
    ("unknown section", "", "blocks: {g: {type: gain, k: 1}}\nwire: []"),
    ("no blocks", "", "name: empty"),
    ("rate zero", "/rate", "rate: 0\nblocks: {g: {type: gain, k: 1}}"),
    ("negative duration", "/duration", "duration: -1\nblocks: {g: {type: gain, k: 1}}"),
    ("unknown solver method", "/solver/method",
     "solver: {method: rk4}\nblocks: {g: {type: gain, k: 1}}"),
    ("solver order 7", "/solver/order", "solver: {order: 7}\nblocks: {g: {type: gain, k: 1}}"),
    ("solver substeps 0", "/solver/substeps",
     "solver: {substeps: 0}\nblocks: {g: {type: gain, k: 1}}"),
    ("unknown solver setting", "/solver", "solver: {tol: 1}\nblocks: {g: {type: gain, k: 1}}"),
    ("parameter name not an identifier", "/parameters",
     "parameters: {1k: 2}\nblocks: {g: {type: gain, k: 1}}"),
    ("variant with plugins", "",
     "extends: base.yaml\nplugins: [libmy.so]"),
    ("variant adding a block of an unknown type", "/blocks/g",
     "extends: base.yaml\nblocks: {g: {type: gian, k: 1}}"),
    ("remove without extends", "",
     "blocks: {g: {type: gain, k: 1}}\nremove: [g]"),
    ("replace_wires entry without an arrow", "/replace_wires/0",
     "extends: base.yaml\nreplace_wires: [g.y]"),
    ("variant with a rate", "", "extends: base.yaml\nrate: 100"),
    ("subsystem without file", "/blocks/role",
     "blocks: {role: {type: subsystem, condition: 1}}"),
    ("plugins not a list", "/plugins",
     "plugins: libmy.so\nblocks: {g: {type: gain, k: 1}}"),
    ("output exposing two ports", "/outputs/y",
     "blocks: {g: {type: gain, k: 1}}\noutputs: {y: [g.y, g.y]}"),
    ("input exposing a block without port", "/inputs/u",
     "blocks: {g: {type: gain, k: 1}}\ninputs: {u: g}"),
    ("unknown parameter in a plugin diagram's known block", "/blocks/g",
     "plugins: [libmy.so]\nblocks: {g: {type: gain, k: 1, kk: 2}}"),
]

SAMPLE_VALUES = {"number": 1.5, "integer": 1, "boolean": True, "string": "x", "vector": [1.0],
                 "matrix": [[1.0]]}


def sample_value(parameter: dict):
    """A value of `parameter`'s type that it allows: for a string that must be one of a list
    (`allowed` is "one of a, b, c"), the first choice."""
    allowed = parameter.get("allowed", "")
    if parameter["type"] == "string" and allowed.startswith("one of "):
        return allowed[len("one of "):].split(", ")[0]
    return SAMPLE_VALUES.get(parameter["type"], 1)


def main() -> int:
    if len(sys.argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    tandem, source = sys.argv[1], pathlib.Path(sys.argv[2])
    schema = json.loads(subprocess.run([tandem, "schema"], check=True, capture_output=True,
                                       text=True).stdout)
    jsonschema.Draft202012Validator.check_schema(schema)
    validator = jsonschema.Draft202012Validator(schema)
    failures = []

    def errors_of(document):
        return sorted(validator.iter_errors(document), key=lambda e: list(e.absolute_path))

    diagrams = sorted((source / "diagrams").rglob("*.yaml"))
    if not diagrams:
        failures.append(f"no diagrams found under {source / 'diagrams'}")
    skipped = []
    for path in diagrams:
        document = load(path.read_text(encoding="utf-8"))
        if isinstance(document, dict) and "study" in document:
            skipped.append(path)  # a parameter study (`tandem sweep`), not a diagram
            continue
        for error in errors_of(document):
            failures.append(f"{path.relative_to(source)}: at {where(error)}: {error.message}")
    for path in skipped:
        print(f"skipped {path.relative_to(source)}: a study for `tandem sweep`, not a diagram")

    catalog = json.loads(subprocess.run([tandem, "blocks", "--json"], check=True,
                                        capture_output=True, text=True).stdout)
    for entry in catalog:
        block = {"type": entry["type"]}
        for parameter in entry["parameters"]:
            if parameter["required"]:
                block[parameter["name"]] = sample_value(parameter)
        for error in errors_of({"blocks": {"b": block}}):
            failures.append(f"block type {entry['type']} with its required parameters: "
                            f"at {where(error)}: {error.message}")
        if not errors_of({"blocks": {"b": dict(block, no_such_parameter=1)}}):
            failures.append(f"block type {entry['type']}: an unknown parameter passes")

    for what, text in RIGHT:
        for error in errors_of(load(text)):
            failures.append(f"right diagram ({what}) fails: at {where(error)}: {error.message}")
    for what, path, text in WRONG:
        errors = errors_of(load(text))
        if not errors:
            failures.append(f"wrong diagram ({what}) passes")
        elif not any(where(error).startswith(path) for error in errors):
            failures.append(f"wrong diagram ({what}) fails elsewhere than at {path or '/'}: " +
                            "; ".join(f"at {where(e)}: {e.message}" for e in errors))

    for failure in failures:
        print(failure, file=sys.stderr)
    print(f"{len(diagrams) - len(skipped)} diagrams, {len(catalog)} block types, {len(RIGHT)} right and "
          f"{len(WRONG)} wrong diagrams checked against `tandem schema`: "
          f"{len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
