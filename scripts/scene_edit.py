"""Edits a scene file's text key by key (the study and the stability matrix run variants of
the scenes in configs/ without copying them) and runs a scene through the coupler."""

import os
import re
import subprocess
import time

import h5py


def set_key(text, section, key, value, occurrence=0):
    """Sets `key = value` in `[section]` (or the occurrence-th `[[section]]`), replacing the key
    where it is and adding it at the end of the section where it is not. `value` is written as
    TOML: str -> quoted, bool -> true/false, list -> [a, b], numbers as repr."""
    if isinstance(value, bool):
        v = "true" if value else "false"
    elif isinstance(value, str):
        v = '"' + value + '"'
    elif isinstance(value, (list, tuple)):
        v = "[" + ", ".join(repr(x) for x in value) + "]"
    else:
        v = repr(value)
    lines = text.split("\n")
    header = re.compile(r"^\s*\[\[?\s*" + re.escape(section) + r"\s*\]\]?\s*(#.*)?$")
    starts = [i for i, line in enumerate(lines) if header.match(line)]
    if len(starts) <= occurrence:
        if occurrence > 0:
            raise KeyError("scene has no occurrence %d of [[%s]]" % (occurrence, section))
        lines += ["", "[%s]" % section, "%s = %s" % (key, v)]
        return "\n".join(lines)
    start = starts[occurrence]
    end = next((i for i in range(start + 1, len(lines)) if re.match(r"^\s*\[", lines[i])), len(lines))
    pattern = re.compile(r"^\s*" + re.escape(key) + r"\s*=")
    for i in range(start + 1, end):
        if pattern.match(lines[i]):
            lines[i] = "%s = %s" % (key, v)
            return "\n".join(lines)
    last = end
    while last - 1 > start and not lines[last - 1].strip():
        last -= 1
    lines.insert(last, "%s = %s" % (key, v))
    return "\n".join(lines)


def remove_key(text, section, key):
    """Removes `key` from `[section]` (a no-op where it is not set)."""
    out, inside = [], False
    for line in text.split("\n"):
        if re.match(r"^\s*\[", line):
            inside = re.match(r"^\s*\[\[?\s*" + re.escape(section) + r"\s*\]\]?", line) is not None
        if inside and re.match(r"^\s*" + re.escape(key) + r"\s*=", line):
            continue
        out.append(line)
    return "\n".join(out)


def remove_section(text, section):
    """Removes [section], [[section]] and their sub-tables ([section.x]) with their keys: e.g.
    'fluid' turns a coupled scene into a dry one (the run then starts no fluid process)."""
    out, inside = [], False
    head = re.compile(r"^\s*\[\[?\s*([^\]]+?)\s*\]\]?")
    for line in text.split("\n"):
        m = head.match(line)
        if m:
            name = m.group(1).strip().strip('"')
            inside = name == section or name.startswith(section + ".")
        if not inside:
            out.append(line)
    return "\n".join(out)


def edit(text, changes):
    """Applies {"section.key": value} (the last dot separates section and key; a section given
    as "solid.material#1" means the second [[solid.material]]; value None removes the key)."""
    for dotted, value in changes.items():
        section, key = dotted.rsplit(".", 1)
        occurrence = 0
        if "#" in section:
            section, n = section.split("#")
            occurrence = int(n)
        text = remove_key(text, section, key) if value is None else set_key(text, section, key, value, occurrence)
    return text


def run_scene(root, scene_text, name, work_dir, timeout_s, bin_dir=None):
    """Runs the scene through build/bin/hydrofrac-coupler (or bin_dir's); returns (exit code,
    wall seconds, the coupler's and solvers' stderr, result file path)."""
    os.makedirs(work_dir, exist_ok=True)
    result = os.path.join(work_dir, name + ".h5")
    scene = os.path.join(work_dir, name + ".toml")
    scene_text = edit(scene_text, {"run.output": result, "run.name": name})
    with open(scene, "w") as f:
        f.write(scene_text)
    if os.path.exists(result):
        os.remove(result)  # a run that stops before writing must not be read from an older one
    coupler = os.path.join(bin_dir or os.path.join(root, "build", "bin"), "hydrofrac-coupler")
    t0 = time.monotonic()
    try:
        p = subprocess.run([coupler, scene, "--quiet"], cwd=root, capture_output=True, text=True, timeout=timeout_s)
        code, log = p.returncode, p.stdout + p.stderr
    except subprocess.TimeoutExpired as e:
        code, log = None, (e.stdout or b"").decode() + (e.stderr or b"").decode()
    return code, time.monotonic() - t0, log, result


def read_result(path):
    """History columns (flat names like 'solid/crack_span_m') and root attributes of a result
    file, or (None, None) where the file does not exist."""
    if not os.path.exists(path):
        return None, None
    with h5py.File(path, "r") as f:
        history = {}
        f["history"].visititems(lambda n, d: history.__setitem__(n, d[()]) if isinstance(d, h5py.Dataset) else None)
        attrs = {k: (v.decode() if isinstance(v, bytes) else v) for k, v in f.attrs.items()}
    return history, attrs
