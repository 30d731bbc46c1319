"""Reading VeloBench results files (results/README.md): the one place that checks the schema
name and version, so every analysis refuses a file it does not understand with one line."""
import json
import pathlib

SCHEMA = "velobench-results"
SCHEMA_VERSION = 1
SCHEMA_FILE = pathlib.Path(__file__).resolve().parent.parent / "results" / "schema" / "results.schema.json"


class ResultsError(Exception):
    """A file that is not a results file this code reads; str() names the file."""


def load(path):
    path = pathlib.Path(path)
    try:
        text = path.read_text()
    except OSError as e:
        raise ResultsError(f"{path}: cannot be read ({e.strerror or e.__class__.__name__})") from None
    except UnicodeDecodeError:
        raise ResultsError(f"{path}: not readable as JSON (not UTF-8 text)") from None
    try:
        data = json.loads(text)
    except ValueError as e:
        raise ResultsError(f"{path}: not readable as JSON ({e.__class__.__name__})") from None
    if not isinstance(data, dict) or data.get("schema") != SCHEMA:
        raise ResultsError(f"{path}: not a VeloBench results file (no \"schema\": \"{SCHEMA}\")")
    if data.get("schema_version") != SCHEMA_VERSION:
        raise ResultsError(f"{path}: results schema version {data.get('schema_version')}, this analysis reads version {SCHEMA_VERSION}")
    return data


def validate(data):
    """Raises jsonschema.ValidationError if `data` does not follow the JSON Schema."""
    import jsonschema
    jsonschema.validate(data, json.loads(SCHEMA_FILE.read_text()))


def ok_cells(data, every_input=False):
    """The measured cells of the file's input, or also those of a matrix's --extra-inputs (the
    occupancy curve's other samples: every other figure compares cells of one sample)."""
    return [c for c in data.get("cells", []) if c.get("status") in ("ok", "partial") and c.get("repetitions")
            and (every_input or "input" not in c.get("config", {}))]


def sample_of(cell, data):
    """The events' file a cell ran on."""
    return cell.get("config", {}).get("input") or data.get("input", {}).get("file", "?")


def tracker_of(cell):
    return cell.get("config", {}).get("tracker", "simd")


def variant_of(cell):
    """The SIMD tracker's variant of a cell: its search and its time window in ns (None in files
    from before they were recorded)."""
    c = cell.get("config", {})
    window = c.get("time_window")
    return (c.get("search", "all"), None if window is None else round(window, 6))  # recorded from a float


def variant_label(variant):
    search, window = variant
    return f"search {search}" + ("" if window is None else f", time window {window:g} ns")


def main_variant(data):
    """The variant the backend figures and the model hold fixed: the paper's search where the file
    has it, then the most frequent time window (the first in the file's order on a tie)."""
    vs = [variant_of(c) for c in ok_cells(data) if tracker_of(c) == "simd"]
    if not vs:
        return None
    pool = [v for v in vs if v[0] == "all"] or vs
    return max(dict.fromkeys(pool), key=pool.count)


def simd_cells(data, every_variant=False):
    """The measured cells of the SIMD tracker of the main variant (what the backend figures and the
    model use), or of every variant."""
    cells = [c for c in ok_cells(data) if tracker_of(c) == "simd"]
    if every_variant:
        return cells
    main = main_variant(data)
    return [c for c in cells if variant_of(c) == main]


def category_percent(physics, category, key="efficiency"):
    """A truth category's rate in % (efficiency, clone_rate, hit_efficiency, ...), or None where the
    input has no reconstructible particle of that category (the Upgrade 2 sample lists no B or D
    decays): a 0 there would read as a measured 0%."""
    c = physics.get("categories", {}).get(category)
    if not c or not c.get("reconstructible"):
        return None
    return 100 * c[key]
