"""Every shipped example model validates against docs/model.schema.json (the
schema `aeropoly schema` generates from the loader's key tables), and the
schema rejects what the loader rejects structurally."""

import json
from pathlib import Path

import pytest
from _require import need

tomllib = need("tomllib")  # Python 3.11+
jsonschema = need("jsonschema")

ROOT = Path(__file__).resolve().parents[2]
SCHEMA = json.loads((ROOT / "docs" / "model.schema.json").read_text())
EXAMPLES = sorted((ROOT / "examples").glob("*.toml"))


def test_the_schema_is_a_valid_draft_7_schema():
    jsonschema.Draft7Validator.check_schema(SCHEMA)


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_every_example_validates(path):
    jsonschema.validate(tomllib.loads(path.read_text()), SCHEMA, cls=jsonschema.Draft7Validator)


def test_there_are_examples():
    assert len(EXAMPLES) >= 16


@pytest.mark.parametrize(
    "text",
    [
        'dofs = ["a"]\nstifness = [[1]]\n',
        'title = "no dofs"\n',
        'dofs = ["a"]\nstiffness = [[1]]\n[inputs.x]\ndescription = "no rhs"\n',
        'dofs = ["a"]\nstiffness = [[1]]\n[[element]]\ndofs = ["a"]\nstructual = [[1]]\n',
        'dofs = ["a"]\nstiffness = [[1]]\n[continuous]\nroot = "hinged"\n',
        'dofs = ["1a"]\nstiffness = [[1]]\n',
    ],
)
def test_the_schema_rejects_structural_mistakes(text):
    with pytest.raises(jsonschema.ValidationError):
        jsonschema.validate(tomllib.loads(text), SCHEMA, cls=jsonschema.Draft7Validator)
