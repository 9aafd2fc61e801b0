# SPDX-License-Identifier: GPL-3.0-or-later
# `cellclutch schema [--plugins]`: the exported JSON Schema is a valid draft
# 2020-12 schema, every shipped model passes it under an independent
# validator (Debian's python3-jsonschema), models with a misspelt key, an
# out-of-range value or a parameter the chosen plugin lacks fail it (and
# `cellclutch check` agrees), and what it says about each key and plugin
# parameter is what the binary's own tables say.
# usage: bash schema.sh PATH_TO_cellclutch SOURCE_DIR
source "$(dirname "$0")/common.bash"
PY=/usr/bin/python3
"$PY" -c 'import jsonschema, yaml' 2>/dev/null ||
    fail "$PY lacks jsonschema or yaml (Debian: python3-jsonschema python3-yaml)"
export CELLCLUTCH_PLUGIN_PATH= # the shipped plugins only

run_cc 0 schema
cp "$TMP/out" "$TMP/plain.json"
run_cc 0 schema --plugins
cp "$TMP/out" "$TMP/plugins.json"
run_cc 2 schema --bogus
expect_in "$TMP/err" "cellclutch schema: unknown option '--bogus'"
run_cc 0 plugins --markdown
cp "$TMP/out" "$TMP/plugins.md"

# validate.py SCHEMA FILE...: one line per file, "ok FILE" or "bad FILE: why"
cat >"$TMP/validate.py" <<'PYEOF'
import json, sys, yaml, jsonschema
schema = json.load(open(sys.argv[1]))
jsonschema.Draft202012Validator.check_schema(schema)
v = jsonschema.Draft202012Validator(schema)
# the keywords are draft-07's too, so an older language server reads the same
old = dict(schema, **{"$schema": "http://json-schema.org/draft-07/schema#"})
jsonschema.Draft7Validator.check_schema(old)
v7 = jsonschema.Draft7Validator(old)
for path in sys.argv[2:]:
    doc = yaml.safe_load(open(path))
    errs = sorted(v.iter_errors(doc), key=lambda e: list(e.absolute_path))
    if bool(errs) != (not v7.is_valid(doc)):
        print("bad", path + ": draft 2020-12 and draft-07 disagree")
        continue
    if errs:
        # the deepest error of each says best what is wrong
        leaves = []
        for e in errs:
            while e.context:  # in an anyOf, the branch of the right type
                kept = [c for c in e.context if c.validator != "type"] or e.context
                e = max(kept, key=lambda c: len(list(c.absolute_path)))
            leaves.append("/".join(map(str, e.absolute_path)) + ": " + e.message)
        print("bad", path + ":", "; ".join(leaves))
    else:
        print("ok", path)
PYEOF

# every shipped model passes both schemas
models=("$SRC"/models/*.yaml)
[ "${#models[@]}" -gt 5 ] || fail "too few models in $SRC/models"
for schema in plain plugins; do
    "$PY" "$TMP/validate.py" "$TMP/$schema.json" "${models[@]}" >"$TMP/v.txt" 2>&1 ||
        { cat "$TMP/v.txt" >&2; fail "the validator failed on the $schema schema"; }
    if grep -v '^ok ' "$TMP/v.txt"; then fail "a shipped model fails the $schema schema"; fi
    [ "$(grep -c '^ok ' "$TMP/v.txt")" -eq "${#models[@]}" ] || fail "not every model was validated"
done

# bad models: each fails the --plugins schema at the key at fault, and the loader refuses it too
bad() { # NAME WHERE YAML
    printf '%s\n' "$3" >"$TMP/$1.yaml"
    "$PY" "$TMP/validate.py" "$TMP/plugins.json" "$TMP/$1.yaml" >"$TMP/v.txt" 2>&1 ||
        { cat "$TMP/v.txt" >&2; fail "the validator failed on $1"; }
    grep -q "^bad .*$2" "$TMP/v.txt" || { cat "$TMP/v.txt" >&2; fail "the schema accepts $1 (or not at $2)"; }
    "$EXE" check "$TMP/$1.yaml" >/dev/null 2>&1 && fail "cellclutch check accepts $1, which the schema refuses"
    return 0
}
bad misspelt 'params: .*Fhs' 'params: {Fhs: 1.5}'
bad out_of_range 'params/r_contr: 1' 'params: {r_contr: 1}'
bad negative_count 'cells/count' 'cells: {count: 0}'
bad top_level 'Additional properties.*cell' 'cell: {count: 2}'
bad wrong_word 'run/integrator' 'run: {integrator: euler}'
bad polarity 'cells/polarity' 'cells: {polarity: [1, 0]}'
bad plugin_param "mechanisms/division: .*'k_dvi' was unexpected" 'mechanisms: {division: {plugin: tension_threshold, k_dvi: 1}}'
bad other_plugins_param "mechanisms/cil: .*'K_prime' was unexpected" 'mechanisms: {cil: {plugin: none, K_prime: 1}}'
bad plugin_range 'mechanisms/speed_load/c' 'mechanisms: {speed_load: {plugin: hill, c: -1}}'
bad unknown_plugin 'mechanisms/cil' 'mechanisms: {cil: relocat}'
bad no_plugin_key 'mechanisms/cil' 'mechanisms: {cil: {K_prime: 1}}'
bad unknown_kind 'mechanisms: .*speedload' 'mechanisms: {speedload: constant}'
bad name_slash 'name' 'name: ../x'
# the plain schema knows no plugin, so a plugin's keys are open there
printf 'mechanisms: {division: {plugin: tension_threshold, k_dvi: 1}}\n' >"$TMP/open.yaml"
"$PY" "$TMP/validate.py" "$TMP/plain.json" "$TMP/open.yaml" | grep -q '^ok ' ||
    fail "the plain schema refuses a plugin parameter it cannot know"
# and a path to a plugin file is a plugin, with its parameters open
printf 'mechanisms: {division: {plugin: ./mine.so, anything: 1}}\n' >"$TMP/path.yaml"
"$PY" "$TMP/validate.py" "$TMP/plugins.json" "$TMP/path.yaml" | grep -q '^ok ' ||
    fail "the schema refuses a plugin named by its path"

# the schema says what the tables say: every plugin of `plugins --markdown`
# with each parameter's type, unit, default and range; the model keys with
# the loader's words; nothing else
cat >"$TMP/compare.py" <<'PYEOF'
import json, re, sys
schema = json.load(open(sys.argv[1]))
md = open(sys.argv[2]).read()
problems = []
mech = schema["properties"]["mechanisms"]["properties"]
from_md = {}  # (kind, plugin) -> {param: (type, unit, default, range)}
kind = plugin = None
for line in md.splitlines():
    m = re.match(r"^## (\w+)$", line)
    if m: kind = m.group(1)
    m = re.match(r"^### `(\w+)`$", line)
    if m:
        plugin = m.group(1)
        from_md[(kind, plugin)] = {}
    m = re.match(r"^\| `(\w+)` \| (\w+) \| (.*?) \| (.*?) \| (.*?) \| .* \|$", line)
    if m and plugin: from_md[(kind, plugin)][m.group(1)] = m.groups()[1:]
from_schema = {}
for k, ks in mech.items():
    obj = ks["anyOf"][1]
    names = obj["properties"]["plugin"]["anyOf"][0]["enum"]
    if names != ks["anyOf"][0]["anyOf"][0]["enum"]: problems.append(k + ": two plugin lists")
    for rule in obj["allOf"]:
        name = rule["if"]["properties"]["plugin"]["const"]
        if name not in names: problems.append(f"{k}: {name} has parameters but is not listed")
        props = dict(rule["then"]["properties"]); props.pop("plugin")
        from_schema[(k, name)] = props
    if sorted(n for (kk, n) in from_schema if kk == k) != sorted(names):
        problems.append(k + ": not every plugin has its parameters")
if sorted(from_md) != sorted(from_schema):
    problems.append(f"plugins differ: markdown {sorted(from_md)} schema {sorted(from_schema)}")
types = {"real": "number", "integer": "integer", "boolean": "boolean"}
for key, params in from_md.items():
    sp = from_schema.get(key, {})
    if sorted(params) != sorted(sp): problems.append(f"{key}: parameters {sorted(params)} vs {sorted(sp)}")
    for p, (typ, unit, default, rng) in params.items():
        s = sp.get(p)
        if not s: continue
        if s["type"] != types[typ]: problems.append(f"{key}.{p}: type {typ} vs {s['type']}")
        if unit != "&mdash;" and f"Unit: {unit}." not in s["description"]:
            problems.append(f"{key}.{p}: unit {unit} not in {s['description']!r}")
        if default == "(optional)":
            if "default" in s: problems.append(f"{key}.{p}: optional but has a default")
        elif typ == "boolean":
            if s.get("default") != (default == "true"): problems.append(f"{key}.{p}: default")
        elif abs(float(default) - s.get("default", float("nan"))) > 1e-5 * max(1, abs(float(default))):
            problems.append(f"{key}.{p}: default {default} vs {s.get('default')}")
        lo = s.get("minimum", s.get("exclusiveMinimum"))
        m = re.search(r"(?:&ge;|&gt;|\[|\() ?(-?[\d.]+(?:e[+-]?\d+)?)", rng)
        if m and (lo is None or abs(float(m.group(1)) - lo) > 1e-5 * max(1, abs(lo))):
            problems.append(f"{key}.{p}: range {rng} vs minimum {lo}")
        if ("&gt;" in rng or rng.startswith("(")) != ("exclusiveMinimum" in s):
            problems.append(f"{key}.{p}: range {rng} vs {s}")
# the model's own keys
params = schema["properties"]["params"]["properties"]
for k, unit in [("L0", "um"), ("v_f", "um/min"), ("K", "1/min"), ("k_cc", "nN/um")]:
    if f"Unit: {unit}." not in params[k]["description"]: problems.append(f"params.{k}: unit")
if params["r_contr"].get("exclusiveMaximum") != 1 or params["r_contr"].get("exclusiveMinimum") != 0:
    problems.append("params.r_contr: range")
if params["N_back"]["type"] != "integer" or params["N_back"].get("default") != 8:
    problems.append("params.N_back")
run = schema["properties"]["run"]["properties"]
if run["seed"].get("maximum") != 2**64 - 1: problems.append("run.seed maximum")
print(json.dumps({"integrator": run["integrator"]["enum"],
                  "detach_probability": run["detach_probability"]["enum"],
                  "polarity": schema["properties"]["cells"]["properties"]["polarity"]["anyOf"][0]["enum"]}))
if problems:
    print("\n".join(problems), file=sys.stderr)
    sys.exit(1)
PYEOF
"$PY" "$TMP/compare.py" "$TMP/plugins.json" "$TMP/plugins.md" >"$TMP/words.json" ||
    fail "the schema and the plugin reference disagree"
# every word the schema lists is one the loader takes
for pair in $("$PY" -c 'import json,sys; d=json.load(open(sys.argv[1]))
print(" ".join(f"{k}={w}" for k in ("integrator","detach_probability") for w in d[k]))
print(" ".join(f"polarity={w}" for w in d["polarity"]))' "$TMP/words.json"); do
    key=${pair%%=*}
    block=run
    [ "$key" = polarity ] && block=cells
    run_cc 0 check --set "$block.$pair" --set cells.count=4
done
grep -q '"held"' "$TMP/words.json" || fail "integrator words missing"
echo "schema: shipped models pass, bad ones fail, and it agrees with the tables"
