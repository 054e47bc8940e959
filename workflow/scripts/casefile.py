# SPDX-License-Identifier: AGPL-3.0-or-later
"""A cohort case: read and check case.json, and turn it into `medialabc run` / `query` arguments.

Shared by the Snakefile (which files a case reads, for Snakemake's inputs) and the step scripts.
Every step writes a JSON file holding either its answer or {"error": "STEP: one line"}, so that a
failing case is a row of the table and not a failed job (see the Snakefile).
"""
import json
import math
import os
import stat

CASE_FILE = "case.json"
MAX_CASE_BYTES = 1 << 20  # a case.json is a few hundred bytes; a bigger one is refused unread
SCHEMA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "schemas", "case.schema.json")


class CaseError(Exception):
    """A case that cannot be run: its message is the case's error line."""


def one_line(text, limit=500):
    """The first non-empty line of a message, tabs and control characters blanked, at most `limit` chars."""
    lines = [l for l in str(text).splitlines() if l.strip()]
    line = "".join(c if c.isprintable() else " " for c in (lines[0] if lines else str(text).strip()))
    return line if len(line) <= limit else line[:limit - 3] + "..."


def write_json(path, value):
    """Written beside and renamed into place, so a killed step never leaves half a file."""
    tmp = path + ".tmp-%d" % os.getpid()
    with open(tmp, "w") as f:
        json.dump(value, f, indent=1, allow_nan=False)
        f.write("\n")
    os.replace(tmp, path)


def read_json(path):
    with open(path) as f:
        return json.load(f)


def _refuse_constant(name):
    raise ValueError("%s is not a number (only finite numbers are allowed)" % name)


def _finite_float(text):
    value = float(text)
    if not math.isfinite(value):
        raise ValueError("%s is not a finite number" % text)
    return value


def load_case(folder):
    """The parsed case.json of `folder`; CaseError when it is missing, too big, not JSON or not finite."""
    path = os.path.join(folder, CASE_FILE)
    try:
        info = os.stat(path)
    except OSError as error:
        raise CaseError("%s: %s" % (CASE_FILE, error.strerror))
    if not stat.S_ISREG(info.st_mode):
        raise CaseError("%s: not a regular file" % CASE_FILE)
    if info.st_size > MAX_CASE_BYTES:
        raise CaseError("%s: %d bytes, over the %d-byte limit of a case file" % (CASE_FILE, info.st_size, MAX_CASE_BYTES))
    try:
        with open(path, "rb") as f:
            text = f.read(MAX_CASE_BYTES + 1).decode("utf-8")
        return json.loads(text, parse_constant=_refuse_constant, parse_float=_finite_float)
    except RecursionError:
        raise CaseError("%s: nested too deeply" % CASE_FILE)
    except UnicodeDecodeError as error:
        raise CaseError("%s: not UTF-8 (%s)" % (CASE_FILE, error.reason))
    except ValueError as error:  # json.JSONDecodeError and the finite-number checks
        raise CaseError("%s: not valid JSON: %s" % (CASE_FILE, one_line(error)))


def validate(case):
    """CaseError naming the first place where `case` breaks case.schema.json."""
    import jsonschema
    with open(SCHEMA) as f:
        schema = json.load(f)
    try:
        errors = sorted(jsonschema.Draft7Validator(schema).iter_errors(case), key=lambda e: list(e.absolute_path))
    except RecursionError:
        raise CaseError("%s: nested too deeply" % CASE_FILE)
    if not errors:
        return
    if not isinstance(case, dict):
        raise CaseError("%s: (top level): not an object" % CASE_FILE)
    # The rules across fields, in words rather than as the schema's repr of the whole case.
    options = case.get("options") if isinstance(case.get("options"), dict) else {}
    if "theta_max" in options and "theta_max_percentile" in options:
        raise CaseError("%s: options: theta_max and theta_max_percentile exclude each other" % CASE_FILE)
    if case.get("obstructions") and "lv" not in case and "lv_label" not in case:
        raise CaseError("%s: obstructions need an LV (\"lv\" or \"lv_label\")" % CASE_FILE)
    error = errors[0]
    where = "/".join(str(p) for p in error.absolute_path) or "(top level)"
    message = error.message
    if len(message) > 200:
        message = "breaks the schema's '%s' rule (%s)" % (error.validator, "/".join(map(str, error.schema_path)))
    raise CaseError("%s: %s: %s" % (CASE_FILE, where, one_line(message)))


def inside(folder, name):
    """The path of file `name` in the case folder; CaseError for an absolute path or one leaving it.

    Checked on the name, not on where symlinks lead: a case may link to meshes kept elsewhere."""
    if not isinstance(name, str) or not name or "\0" in name:
        raise CaseError("%s: a file name must be a non-empty string" % CASE_FILE)
    if os.path.isabs(name) or os.path.normpath(name).split(os.sep)[0] == os.pardir:
        raise CaseError("%s: '%s' is outside the case folder (names are relative to it and stay inside)"
                        % (CASE_FILE, one_line(name, 200)))
    return os.path.join(folder, os.path.normpath(name))


def named_files(case):
    """The file names a (schema-valid or not) case names, in order: meshes, labelmap, LV."""
    names = []
    if not isinstance(case, dict):
        return names
    for artery in case.get("arteries", []) if isinstance(case.get("arteries"), list) else []:
        if isinstance(artery, dict) and isinstance(artery.get("mesh"), str):
            names.append(artery["mesh"])
    for key in ("labelmap", "lv"):
        if isinstance(case.get(key), str):
            names.append(case[key])
    return names


def input_files(folder):
    """The existing files a case reads besides case.json, for Snakemake: a case whose case.json or a
    named file is broken still has inputs, and its validation then says what is wrong."""
    try:
        case = load_case(folder)
    except CaseError:
        return []
    files = []
    for name in named_files(case):
        try:
            path = inside(folder, name)
        except CaseError:
            continue
        if os.path.isfile(path) and path not in files:
            files.append(path)
    return files


def point_arg(point):
    return ",".join(repr(float(c)) for c in point)


def run_arguments(folder, case):
    """`medialabc run` arguments of a schema-valid case (paths inside the folder, files present), but --out."""
    def existing(name):
        path = inside(folder, name)
        if not os.path.isfile(path):
            raise CaseError("%s: '%s' is not a file in the case folder" % (CASE_FILE, one_line(name, 200)))
        return path

    for name in named_files(case):  # a path leaving the folder is refused before any missing file
        inside(folder, name)
    args = ["run"]
    if "labelmap" in case:
        args += ["--labelmap", existing(case["labelmap"])]
    for artery in case["arteries"]:
        if "mesh" in artery:
            args += ["--artery", existing(artery["mesh"])]
        else:
            args += ["--artery-label", str(artery["label"])]
        for root in artery.get("roots", []):
            args += ["--root", point_arg(root)]
    if "lv" in case:
        args += ["--lv", existing(case["lv"])]
    for key, flag in (("lv_label", "--lv-label"), ("aorta_label", "--aorta-label")):
        if key in case:
            args += [flag, str(case[key])]
    options = case.get("options", {})
    for key, flag in (("delta_min", "--delta-min"), ("theta_max_percentile", "--theta-max-percentile"),
                      ("theta_max", "--theta-max"), ("assignment", "--assignment"),
                      ("lv_tets", "--lv-tets")):
        if key in options:
            args += [flag, options[key] if isinstance(options[key], str) else repr(float(options[key]))]
    for segment in options.get("no_territory", []):
        args += ["--no-territory", str(segment)]
    for key in ("no_prune", "no_recenter", "no_junction", "repair", "ras"):
        if options.get(key):
            args.append("--" + key.replace("_", "-"))
    if "scale" in options:
        scale = options["scale"]
        args += ["--scale", point_arg(scale) if isinstance(scale, list) else repr(float(scale))]
    return args


def query_arguments(case, result, out):
    """`medialabc query` arguments for the case's obstructions (None when it has none)."""
    obstructions = case.get("obstructions", [])
    if not obstructions:
        return None
    args = ["query", "--result", result]
    for point in obstructions:
        args += ["--obstruction", point_arg(point)]
    if case.get("options", {}).get("ras"):
        args.append("--ras")
    return args + ["--out", out]


def _labelmap_voxels(path):
    """The voxel count from a labelmap's header (NIfTI, NRRD, MetaImage), or None when unread."""
    import gzip
    import struct
    try:
        opener = gzip.open if path.endswith(".gz") else open
        with opener(path, "rb") as f:
            head = f.read(4096)
        if path.endswith((".nii", ".nii.gz")) and len(head) >= 348:
            for order in "<>":
                if struct.unpack(order + "i", head[:4])[0] == 348:
                    dim = struct.unpack(order + "8h", head[40:56])
                    count = 1
                    for d in dim[1:1 + max(0, min(dim[0], 7))]:
                        count *= max(1, d)
                    return count
        text = head.decode("latin-1")
        for line in text.splitlines():
            key, _, value = line.partition(":" if path.endswith(".nrrd") else "=")
            if key.strip().lower() in ("sizes", "dimsize"):
                count = 1
                for d in value.split():
                    count *= max(1, int(d))
                return count
    except (OSError, ValueError, EOFError, struct.error):
        return None
    return None


def estimate_mem_mb(files):
    """Peak memory of `medialabc run` on these inputs, in MB, with a margin: measured 220 MB for two
    arteries and a 70k-face LV (5.5 MB of STL) and 826 MB for a 4.8 M-voxel labelmap (README)."""
    mb = 256.0
    for path in files:
        try:
            size = os.path.getsize(path) / 1e6
        except OSError:
            continue
        if path.endswith((".nii", ".nii.gz", ".nrrd", ".mha", ".mhd")):
            voxels = _labelmap_voxels(path)
            mb += voxels * 250e-6 if voxels else size * 500  # a compressed labelmap: guess generously
        else:
            mb += size * 80
    return int(math.ceil(mb / 64.0) * 64)
