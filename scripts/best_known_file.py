"""data/movements/best_known.json as the results scripts write it: one entry a line."""
import json


def write_best_known(path, doc):
    with open(path, "w") as f:
        f.write('{\n  "description": ' + json.dumps(doc["description"]) + ',\n  "results": [\n')
        f.write(",\n".join("    " + json.dumps(r) for r in doc["results"]))
        f.write("\n  ]\n}\n")
