"""Tables shared by the pages: provenance, the scene's assumed values, and every number of a
metrics.json record rendered generically (all keys, nested dicts as dotted names, lists of
records as their own tables), so measures added to metrics.json show without code changes."""
import math
import os

from .htmlpage import esc, fmt, status_badge


def branch_text(provenance):
    """Where a branched run (`twinflume run --branch-from`) went on from: its rows before that are
    the parent's."""
    b = provenance.get("branched_from")
    if not b:
        return "-"
    parent = os.path.splitext(os.path.basename(b.get("scene") or "?"))[0]
    commit = str(b.get("commit", "?"))
    return f"t = {b['time_s']:.2f} s of {parent} ({commit[:7]}{'-dirty' if commit.endswith('-dirty') else ''})"


def provenance_table(runs):
    head = ["scene", "solver", "dx (m)", "commit", "started (UTC)", "finished (UTC)", "host", "threads",
            "version", "scene SHA-256", "branched from", "run folder"]
    out = ["<table><tr>" + "".join(f"<th>{esc(h)}</th>" for h in head) + "</tr>"]
    for r in runs:
        p = r.get("provenance", {})
        cells = [r["scene"], r["solver"], f"{r['dx']:g}", p.get("commit", "?"), p.get("started_utc", "?"),
                 p.get("finished_utc") or "?", p.get("host", "?"), p.get("threads", "?"),
                 p.get("twinflume_version", "?"), (p.get("scene_sha256") or "?")[:12], branch_text(p), r["run_dir"]]
        out.append("<tr>" + "".join(f"<td>{esc(c)}</td>" for c in cells) + "</tr>")
    out.append("</table>")
    return "".join(out)


def assumed_table(info):
    if not info.get("assumed"):
        return "<p>No assumed values.</p>"
    out = ["<table><tr><th></th><th>key</th><th>why it is an assumption</th></tr>"]
    for key, why in sorted(info["assumed"].items()):
        out.append(f'<tr><td><span class="badge warn">ASSUMED</span></td><td><code>{esc(key)}</code></td>'
                   f"<td>{esc(why)}</td></tr>")
    out.append("</table>")
    return "".join(out)


# ---- Generic rendering of metrics.json records.

def any_value(v):
    """Any JSON value as table text: numbers to 4 significant digits, lists inline."""
    if isinstance(v, bool):
        return "yes" if v else "no"
    if isinstance(v, int):
        return esc(v)
    if isinstance(v, float):
        return fmt(v) if math.isfinite(v) else "&ndash;"
    if isinstance(v, list):
        return "[" + ", ".join(any_value(x) for x in v) + "]"
    if isinstance(v, dict):
        return "; ".join(f"{esc(k)}: {any_value(x)}" for k, x in v.items())
    return fmt(v)


def as_records(v):
    """A list of dicts, or a dict of dicts (named by their key), as a list of dicts; else None."""
    if isinstance(v, list) and v and all(isinstance(x, dict) for x in v):
        return v
    if isinstance(v, dict) and v and all(isinstance(x, dict) for x in v.values()):
        return [{"name": k, **x} for k, x in v.items()]
    return None


def flatten(record, prefix=""):
    """(dotted key, value) pairs of a record; nested dicts are opened, lists of records are not
    (they are collections with their own table: see collections_of)."""
    out = []
    for k, v in record.items():
        key = f"{prefix}{k}"
        if isinstance(v, dict) and v and as_records(v) is None:
            out += flatten(v, key + ".")
        elif as_records(v) is None:
            out.append((key, v))
    return out


def collections_of(record, prefix=""):
    """{dotted key: list of records} for every list (or dict) of records in a record, at any depth."""
    out = {}
    for k, v in record.items():
        recs = as_records(v)
        if recs is not None:
            out[prefix + k] = recs
        elif isinstance(v, dict):
            out.update(collections_of(v, prefix + k + "."))
    return out


def union_keys(records):
    keys = []
    for r in records:
        for k, _ in flatten(r):
            if k not in keys:
                keys.append(k)
    return keys


def key_value_table(record):
    pairs = flatten(record)
    if not pairs:
        return ""
    return ("<table><tr><th>key</th><th>value</th></tr>" +
            "".join(f"<tr><td><code>{esc(k)}</code></td><td>{any_value(v)}</td></tr>" for k, v in pairs) +
            "</table>")


def records_table(records, lead=None):
    """One row per record, one column per key of any record (dotted for nested dicts). lead: the
    first columns, as (header, list of cell texts); the records' own cells follow."""
    keys = union_keys(records)
    if not keys:
        return ""
    lead = lead or []
    head = [h for h, _ in lead] + keys
    out = ["<table><tr>" + "".join(f"<th>{esc(h)}</th>" for h in head) + "</tr>"]
    for i, r in enumerate(records):
        flat = dict(flatten(r))
        cells = [cells[i] for _, cells in lead] + [any_value(flat[k]) if k in flat else "" for k in keys]
        out.append("<tr>" + "".join(f"<td>{c}</td>" for c in cells) + "</tr>")
    out.append("</table>")
    return "".join(out)


RUN_IDENTITY = ("scene", "solver", "dx", "status", "reason", "run_dir", "provenance")


def run_numbers_table(runs):
    """Every scalar of every run record (identity and provenance aside): one row per key, one
    column per run, the status and reason on top. Collections (gauges, probes) have their own
    tables (run_collection_tables)."""
    if not runs:
        return ""
    keys = []
    for r in runs:
        for k, v in flatten({k: v for k, v in r.items() if k not in RUN_IDENTITY}):
            if k not in keys and v != []:
                keys.append(k)
    out = ["<table><tr><th>run</th>" + "".join(f"<th>{esc(r['solver'].upper())}<br>dx = {r['dx']:g} m</th>"
                                                  for r in runs) + "</tr>",
           "<tr><td>status</td>" + "".join(f"<td>{status_badge(r['status'])}</td>" for r in runs) + "</tr>",
           "<tr><td>reason</td>" + "".join(f"<td>{esc(r.get('reason') or '')}</td>" for r in runs) + "</tr>"]
    flats = [dict(flatten(r)) for r in runs]
    for k in keys:
        out.append(f"<tr><td><code>{esc(k)}</code></td>" +
                   "".join(f"<td>{any_value(f[k]) if k in f else ''}</td>" for f in flats) + "</tr>")
    out.append("</table>")
    return "".join(out)


def run_collection_tables(runs, heading):
    """For each list of records in the run records (per gauge, per probe, ...): one table, a row
    per run and record. Runs that did not complete are listed as not a result."""
    names = []
    for r in runs:
        for k in collections_of({k: v for k, v in r.items() if k != "provenance"}):
            if k not in names:
                names.append(k)
    out = []
    for name in names:
        rows, solvers, dxs, status = [], [], [], []
        for r in runs:
            recs = collections_of(r).get(name, [])
            if r["status"] != "completed":
                out_of = f"not a result: {r['status']}"
                if recs:
                    rows.append({})
                    solvers.append(r["solver"].upper())
                    dxs.append(f"{r['dx']:g}")
                    status.append(out_of)
                continue
            for rec in recs:
                rows.append(rec)
                solvers.append(r["solver"].upper())
                dxs.append(f"{r['dx']:g}")
                status.append("")
        if rows:
            out.append(f"<h4>{esc(heading)} <code>{esc(name)}</code></h4>" +
                       records_table(rows, [("solver", solvers), ("dx (m)", dxs), ("note", status)]))
    return "".join(out)
