#!/usr/bin/env python3
"""deploy/grafana/ttr.json: the dashboard parses, its panels are well formed, and
every PromQL expression (panel targets and template queries) names only metrics
the server exports, with labels those metrics carry, and uses histograms through
their _bucket/_count/_sum series only.

What the server exports comes from a live scrape: the test starts ttr-stack on
free loopback ports (--address and --metrics_address port 0, read back from its
log), plays the demo conversation data/demo/1-two-cups.json with ttr-client so
the domain counters appear, reads /metrics, and stops the stack by PID. Families
that only appear once something fails (ttr_store_errors_total) are taken from the
names declared in common/metrics.cc; every family seen live must be declared
there too, so that list cannot drift. Every declared family must have a panel.

Environment: TTR_BIN_DIR (default build/bin) holds ttr-stack and ttr-client,
TTR_BUILD_DIR (default build) holds models/. Exit 0 on success, 1 with reasons.
"""
import json
import os
import re
import signal
import subprocess
import sys
import threading
import time
import urllib.request

ROOT = os.path.normpath(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", ".."))
DASHBOARD = os.path.join(ROOT, "deploy", "grafana", "ttr.json")
METRICS_CC = os.path.join(ROOT, "common", "metrics.cc")
# Labels Prometheus adds to every scraped series (not exported by the server).
TARGET_LABELS = {"job", "instance"}
PROMQL_FUNCTIONS = {"rate", "increase", "irate", "histogram_quantile", "sum", "avg", "max",
                    "min", "count", "topk", "label_values", "by", "without", "on", "ignoring"}
problems = []


def check(condition, message):
    if not condition:
        problems.append(message)


def repo_path(value):
    return value if os.path.isabs(value) else os.path.join(ROOT, value)


# --- What the server exports -------------------------------------------------------

def parse_exposition(text):
    """{family: {"type": t, "labels": set}} from Prometheus text format 0.0.4."""
    families = {}
    for line in text.splitlines():
        m = re.match(r"# TYPE (\S+) (\S+)$", line)
        if m:
            families[m.group(1)] = {"type": m.group(2), "labels": set()}
            continue
        if not line or line.startswith("#"):
            continue
        m = re.match(r"([a-zA-Z_:][a-zA-Z0-9_:]*)(\{([^}]*)\})?\s", line)
        if not m:
            continue
        name = m.group(1)
        family = name if name in families else re.sub(r"_(bucket|count|sum)$", "", name)
        if family in families:
            labels = set(re.findall(r'([a-zA-Z_][a-zA-Z0-9_]*)="', m.group(3) or ""))
            families[family]["labels"] |= labels - {"le"}
    return families


def scrape_live():
    """Starts ttr-stack, plays the demo conversation, returns its parsed /metrics."""
    bin_dir = repo_path(os.environ.get("TTR_BIN_DIR", "build/bin"))
    models = repo_path(os.path.join(os.environ.get("TTR_BUILD_DIR", "build"), "models"))
    stack_bin = os.path.join(bin_dir, "ttr-stack")
    if not os.access(stack_bin, os.X_OK):
        problems.append("%s is missing: build ttr-stack (scripts/setup.sh) or set TTR_BIN_DIR"
                        % stack_bin)
        return None
    argv = [stack_bin, "--address=127.0.0.1:0", "--metrics_address=127.0.0.1:0",
            "--language_models_dir=" + models, "--captioning_models_dir=" + models]
    process = subprocess.Popen(argv, cwd=ROOT, stdin=subprocess.DEVNULL, stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True)
    lines = []
    ports = {}
    ready = threading.Event()

    def drain():
        for line in process.stdout:
            lines.append(line)
            m = re.search(r"metrics on http://[0-9.]+:(\d+)/metrics", line)
            if m:
                ports["metrics"] = int(m.group(1))
            m = re.search(r"ttr-stack listening on 127\.0\.0\.1:(\d+)", line)
            if m:
                ports["grpc"] = int(m.group(1))
            if len(ports) == 2:
                ready.set()
        ready.set()  # The stack exited.

    threading.Thread(target=drain, daemon=True).start()
    try:
        if not ready.wait(60) or len(ports) != 2:
            problems.append("ttr-stack did not report its ports within 60 s:\n" + "".join(lines))
            return None
        chat = subprocess.run([os.path.join(bin_dir, "ttr-client"), "converse",
                               "--address=127.0.0.1:%d" % ports["grpc"],
                               "--script=data/demo/1-two-cups.json"],
                              cwd=ROOT, capture_output=True, text=True, timeout=60)
        if chat.returncode != 0:
            problems.append("ttr-client converse failed (%d): %s" % (chat.returncode, chat.stderr))
            return None
        url = "http://127.0.0.1:%d/metrics" % ports["metrics"]
        with urllib.request.urlopen(url, timeout=10) as response:
            return parse_exposition(response.read().decode("utf-8"))
    finally:
        if process.poll() is None:
            process.send_signal(signal.SIGTERM)  # Our own child, by PID.
            try:
                process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                process.kill()
                process.wait(timeout=5)


def declared_families():
    """{family: type} of the names common/metrics.cc registers."""
    with open(METRICS_CC) as f:
        source = f.read()
    families = {}
    for kind, name in re.findall(r'(Counter|Histogram)\(\s*"(ttr_[a-z0-9_]+)"', source):
        families[name] = "counter" if kind == "Counter" else "histogram"
    return families


# --- What the dashboard asks for ---------------------------------------------------

def expressions(dashboard):
    """(where, expr) for every panel target and query-variable of the dashboard."""
    found = []

    def walk(panels):
        for panel in panels:
            for target in panel.get("targets", []):
                found.append(("panel '%s' target %s" % (panel.get("title"), target.get("refId")),
                              target.get("expr", "")))
            walk(panel.get("panels", []))

    walk(dashboard.get("panels", []))
    for variable in dashboard.get("templating", {}).get("list", []):
        if variable.get("type") == "query":
            query = variable.get("query")
            if isinstance(query, dict):
                query = query.get("query", "")
            found.append(("variable '%s'" % variable.get("name"), query or ""))
    return found


def selectors(expr):
    """(metric, {label: None}) for each metric name in `expr`, with its selector labels."""
    found = []
    for m in re.finditer(r"\b(ttr_[a-z0-9_]+)\s*(\{([^}]*)\})?", expr):
        labels = set(re.findall(r"([a-zA-Z_][a-zA-Z0-9_]*)\s*(?:=~|!~|!=|=)", m.group(3) or ""))
        found.append((m.group(1), labels))
    return found


def grouping_labels(expr):
    labels = set()
    for group in re.findall(r"\b(?:by|without)\s*\(([^)]*)\)", expr):
        labels |= {label.strip() for label in group.split(",") if label.strip()}
    return labels


def balanced(expr):
    stack = []
    pairs = {")": "(", "}": "{", "]": "["}
    in_string = False
    for c in expr:
        if c == '"':
            in_string = not in_string
        elif in_string:
            continue
        elif c in "({[":
            stack.append(c)
        elif c in pairs:
            if not stack or stack.pop() != pairs[c]:
                return False
    return not stack and not in_string


def check_expression(where, expr, exported):
    check(expr.strip() != "", "%s: empty expression" % where)
    check(balanced(expr), "%s: unbalanced brackets or quotes: %s" % (where, expr))
    for function in re.findall(r"\b([a-z_]+)\s*\(", expr):
        check(function in PROMQL_FUNCTIONS, "%s: unexpected function %s()" % (where, function))
    names = selectors(expr)
    check(names, "%s: names no ttr_ metric: %s" % (where, expr))
    labels_available = set(TARGET_LABELS)
    for series, labels in names:
        family, suffix = series, ""
        m = re.match(r"(.*)_(bucket|count|sum)$", series)
        if m and m.group(1) in exported and exported[m.group(1)]["type"] == "histogram":
            family, suffix = m.group(1), m.group(2)
        info = exported.get(family)
        if info is None:
            problems.append("%s: %s is not a metric the server exports" % (where, series))
            continue
        if info["type"] == "histogram":
            check(suffix != "", "%s: %s is a histogram: use %s_bucket, _count or _sum"
                  % (where, family, family))
            if "histogram_quantile" in expr:
                check(suffix == "bucket" or "_bucket" in expr,
                      "%s: histogram_quantile needs %s_bucket" % (where, family))
        if info["labels"] is not None:
            allowed = info["labels"] | TARGET_LABELS | ({"le"} if suffix == "bucket" else set())
            for label in labels - allowed:
                problems.append("%s: %s has no label '%s' (it has %s)"
                                % (where, family, label, ", ".join(sorted(info["labels"]))))
            labels_available |= allowed
        else:
            labels_available = None  # Labels unknown (not seen live): do not check grouping.
    if labels_available is not None:
        for label in grouping_labels(expr) - labels_available:
            problems.append("%s: groups by '%s', which none of its metrics has" % (where, label))
    if "histogram_quantile" in expr:
        for group in re.findall(r"\bby\s*\(([^)]*)\)", expr):
            check("le" in [g.strip() for g in group.split(",")],
                  "%s: histogram_quantile over sum by (...) without le" % where)
    return [series for series, _ in names]


def check_structure(dashboard):
    check(dashboard.get("uid") and dashboard.get("title"), "dashboard: needs uid and title")
    ids = []

    def walk(panels):
        for panel in panels:
            ids.append(panel.get("id"))
            title = panel.get("title", "?")
            check(isinstance(panel.get("gridPos"), dict) and
                  all(k in panel["gridPos"] for k in ("x", "y", "w", "h")),
                  "panel '%s': gridPos needs x, y, w, h" % title)
            if panel.get("type") != "row":
                check(panel.get("targets"), "panel '%s': no targets" % title)
                check(panel.get("datasource", {}).get("uid") == "${datasource}",
                      "panel '%s': datasource should be the ${datasource} variable" % title)
                refs = [t.get("refId") for t in panel.get("targets", [])]
                check(len(refs) == len(set(refs)) and all(refs),
                      "panel '%s': targets need distinct refIds" % title)
            walk(panel.get("panels", []))

    walk(dashboard.get("panels", []))
    check(len(ids) == len(set(ids)) and None not in ids, "dashboard: panel ids must be distinct")
    names = [v.get("name") for v in dashboard.get("templating", {}).get("list", [])]
    check("datasource" in names, "dashboard: needs a 'datasource' variable")


def main():
    try:
        with open(DASHBOARD) as f:
            dashboard = json.load(f)
    except (OSError, ValueError) as e:
        print("grafana test: %s: %s" % (DASHBOARD, e))
        return 1
    check_structure(dashboard)

    declared = declared_families()
    check(declared, "common/metrics.cc: found no declared metric names")
    live = scrape_live()
    if live is None:
        print("\n".join("FAIL " + p for p in problems))
        return 1
    live = {name: info for name, info in live.items() if name.startswith("ttr_")}
    for name, info in sorted(live.items()):
        check(declared.get(name) == info["type"],
              "/metrics has %s (%s), not declared so in common/metrics.cc" % (name, info["type"]))
    exported = dict(live)
    for name, kind in declared.items():
        exported.setdefault(name, {"type": kind, "labels": None})  # Not seen live.
    print("live /metrics families: %s" % ", ".join(sorted(live)))
    only_declared = sorted(set(declared) - set(live))
    print("from common/metrics.cc only (not bumped by the demo): %s"
          % (", ".join(only_declared) or "none"))

    used = set()
    all_exprs = expressions(dashboard)
    for where, expr in all_exprs:
        for series in check_expression(where, expr, exported):
            used.add(re.sub(r"_(bucket|count|sum)$", "", series) if
                     re.sub(r"_(bucket|count|sum)$", "", series) in exported else series)
    for name in sorted(declared):
        check(name in used, "no panel shows %s (declared in common/metrics.cc)" % name)

    if problems:
        print("\n".join("FAIL " + p for p in problems))
        return 1
    print("ok   %d expressions name only exported metrics; every one of %d families has a panel"
          % (len(all_exprs), len(declared)))
    return 0


if __name__ == "__main__":
    sys.exit(main())
