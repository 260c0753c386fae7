import json, sys, collections
ACTS = {"affirm", "deny", "select", "any", "rephrase", "abort", "unclear"}
STATES = {"NQ", "AA", "IMA", "AM", "ANF", "AOA", "NF"}
errs = 0; acts = collections.Counter(); states = collections.Counter(); cross = collections.Counter()
seen_ans = set(); ids = set(); withchoice = 0
for ln, line in enumerate(open(sys.argv[1], encoding="utf-8"), 1):
    def bad(m):
        global errs; errs += 1; print("line %d: %s" % (ln, m))
    try: d = json.loads(line)
    except Exception as e: bad("parse: %s" % e); continue
    for k in ("id", "state", "argument", "question", "candidates", "answer", "act", "split"):
        if k not in d: bad("missing " + k)
    if d["id"] in ids: bad("dup id")
    ids.add(d["id"])
    if d["act"] not in ACTS: bad("act " + d["act"])
    if d["state"] not in STATES: bad("state")
    if d["split"] != "test": bad("split")
    c = d["candidates"]
    for x in c:
        b = x["box"]
        if len(b) != 4 or b[0] < 0 or b[1] < 0 or b[0]+b[2] > 640 or b[1]+b[3] > 480 or b[2] <= 0 or b[3] <= 0: bad("box %s" % b)
    st = d["state"]
    if st in ("AA", "AOA") and not 2 <= len(c) <= 4: bad("AA/AOA needs 2-4 candidates")
    if st in ("IMA", "AM", "ANF") and len(c) != 1: bad("yes/no state needs 1 candidate")
    if "choice" in d:
        withchoice += 1
        ch = d["choice"]
        if not isinstance(ch, int) or not 0 <= ch < len(c): bad("choice out of range")
        if d["act"] not in ("select", "rephrase"): bad("choice on act " + d["act"])
    elif d["act"] == "select": bad("select without choice")
    a = d["answer"].strip().lower()
    if a in seen_ans: bad("duplicate answer: " + a)
    seen_ans.add(a)
    acts[d["act"]] += 1; states[st] += 1; cross[(st, d["act"])] += 1
print("items", len(ids), "errors", errs, "with choice", withchoice)
print("acts", dict(acts)); print("states", dict(states))
A = ["affirm", "deny", "select", "any", "rephrase", "abort", "unclear"]
print("state  " + " ".join("%8s" % a for a in A) + "   total")
for s in ["AA", "AOA", "IMA", "AM", "ANF", "NF"]:
    print("%-6s " % s + " ".join("%8d" % cross[(s, a)] for a in A) + "   %5d" % states[s])
sys.exit(1 if errs else 0)
