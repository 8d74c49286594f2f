#!/usr/bin/env python3
"""The editor-facing parts of the committed JSON Schema: a real $id, a description and a markdownDescription on
every key, the SI unit in the description of every quantity, machine-readable defaults that the schema itself
accepts, and unit patterns that take and refuse values as dpmapp does (run by Python's validator here; the bad
cases run check-jsonschema's).
Usage: test_schema_annotations.py <schema file>    (with the .venv python: jsonschema is installed there)
"""
import json
import pathlib
import sys
import unittest

import jsonschema
import referencing

SCHEMA = json.loads(pathlib.Path(sys.argv[1]).read_text())


def keys_with_pointers(node, pointer=""):
    """Every (JSON pointer, schema) of a key declared under some 'properties', anywhere in the schema."""
    if isinstance(node, dict):
        for name, value in node.items():
            here = f"{pointer}/{name.replace('~', '~0').replace('/', '~1')}"
            if name == "properties" and not pointer.endswith("/if"):  # the discriminator's condition
                for key, sub in value.items():
                    yield f"{here}/{key}", key, sub
            yield from keys_with_pointers(value, here)
    elif isinstance(node, list):
        for i, value in enumerate(node):
            yield from keys_with_pointers(value, f"{pointer}/{i}")


def validator_at(pointer):
    resource = referencing.jsonschema.DRAFT202012.create_resource(SCHEMA)
    registry = referencing.Registry().with_resource(SCHEMA["$id"], resource)
    return jsonschema.Draft202012Validator({"$ref": f"{SCHEMA['$id']}#{pointer}"}, registry=registry)


class SchemaAnnotations(unittest.TestCase):
    def test_id_is_a_stable_identifier(self):
        self.assertEqual(SCHEMA["$id"], "urn:dpmapp:schema:case")
        jsonschema.Draft202012Validator.check_schema(SCHEMA)

    def test_every_key_is_described_for_editors(self):
        for pointer, key, sub in keys_with_pointers(SCHEMA):
            with self.subTest(pointer):
                self.assertTrue(sub.get("description"), "no description")
                if key != "type":
                    self.assertTrue(sub.get("markdownDescription"), "no markdownDescription")

    def test_every_quantity_states_its_si_unit(self):
        quantities = 0
        for pointer, key, sub in keys_with_pointers(SCHEMA):
            text = json.dumps({k: v for k, v in sub.items() if k not in ("description", "markdownDescription")})
            if '"#/$defs/quantity.' in text and '"properties"' not in text:
                quantities += 1
                with self.subTest(pointer):
                    self.assertIn("[SI unit: ", sub["description"])
                    self.assertIn("SI unit `", sub["markdownDescription"])
        self.assertGreater(quantities, 50)

    def test_defaults_are_values_the_schema_accepts(self):
        defaults = 0
        for pointer, key, sub in keys_with_pointers(SCHEMA):
            if "default" in sub:
                defaults += 1
                with self.subTest(pointer, default=sub["default"]):
                    errors = [e.message for e in validator_at(pointer).iter_errors(sub["default"])]
                    self.assertEqual(errors, [])
        self.assertGreater(defaults, 30)

    def test_units_of_the_right_dimension_only(self):
        density = validator_at("/properties/species/items/properties/density")
        for ok in [2500, "2500", "2500 kg/m^3", "2.5 g/cm^3", "2500 kg m^-3", "2.5 kg/L", "2500kg/m^3"]:
            self.assertTrue(density.is_valid(ok), ok)
        for bad in ["2 mm", "2500 kg/m^2", "2500 kg/mm", "-2500 kg/m^3", "0 kg/m^3", "2500 kg/m^4294967299", "dense"]:
            self.assertFalse(density.is_valid(bad), bad)
        # Three or more factors: the schema takes well-formed units of known symbols, dpmapp checks the dimension.
        torsion = validator_at("/$defs/torsion_resistance.spring_dashpot_slider/properties/stiffness")
        self.assertTrue(torsion.is_valid("1e-6 N m/rad"))
        self.assertFalse(torsion.is_valid("1e-6 N mmm/rad"))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
