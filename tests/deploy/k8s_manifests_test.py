#!/usr/bin/env python3
"""deploy/k8s: every manifest parses as YAML, and the checks an operator relies on
hold: each ttr tier has a Deployment with gRPC readiness and liveness probes and
CPU/memory requests and limits, a Service (headless for the stateless tiers, so
round_robin sees every pod), an HPA for the stateless tiers, Redis for sessions,
and kustomization.yaml lists every file. Exit 0 on success, 1 with the reasons."""
import os
import sys

try:
    import yaml
except ImportError:  # The Debian package python3-yaml serves /usr/bin/python3.
    if sys.executable != "/usr/bin/python3" and os.path.exists("/usr/bin/python3"):
        os.execv("/usr/bin/python3", ["/usr/bin/python3"] + sys.argv)
    print("k8s test: PyYAML missing (apt-get install python3-yaml)")
    sys.exit(1)

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..")
K8S = os.path.join(ROOT, "deploy", "k8s")
TIERS = ["captioning", "language", "grounding", "dialogue", "session"]
STATELESS = TIERS[:4]
problems = []


def check(condition, message):
    if not condition:
        problems.append(message)


docs = {}
files = sorted(f for f in os.listdir(K8S) if f.endswith(".yaml"))
for name in files:
    with open(os.path.join(K8S, name)) as f:
        try:
            loaded = [d for d in yaml.safe_load_all(f) if d is not None]
        except yaml.YAMLError as e:
            problems.append("%s: not YAML: %s" % (name, e))
            continue
    for d in loaded:
        check(isinstance(d, dict) and "kind" in d, "%s: a document without kind" % name)
        if isinstance(d, dict) and "kind" in d:
            key = (d["kind"], d.get("metadata", {}).get("name", ""))
            check(key not in docs, "%s: duplicate %s/%s" % (name, key[0], key[1]))
            docs[key] = d

kustomization = docs.get(("Kustomization", ""))
check(kustomization is not None, "kustomization.yaml: missing")
if kustomization:
    listed = set(kustomization.get("resources", []))
    for name in files:
        if name != "kustomization.yaml":
            check(name in listed, "kustomization.yaml: does not list %s" % name)


def container(kind, name):
    d = docs.get((kind, name))
    if d is None:
        return None
    return d["spec"]["template"]["spec"]["containers"][0]


for tier in TIERS:
    c = container("Deployment", tier)
    check(c is not None, "%s: no Deployment" % tier)
    if c is None:
        continue
    for probe in ("readinessProbe", "livenessProbe"):
        p = c.get(probe, {})
        check(p.get("grpc", {}).get("port") == 50051, "%s: %s is not gRPC on 50051" % (tier, probe))
    res = c.get("resources", {})
    for part in ("requests", "limits"):
        for r in ("cpu", "memory"):
            check(r in res.get(part, {}), "%s: resources.%s.%s missing" % (tier, part, r))
    env = {e["name"]: e.get("value") for e in c.get("env", [])}
    check(env.get("TTR_SERVER") == tier, "%s: TTR_SERVER is not %s" % (tier, tier))
    svc = docs.get(("Service", tier))
    check(svc is not None, "%s: no Service" % tier)
    if tier in STATELESS and svc is not None:
        check(svc["spec"].get("clusterIP") == "None", "%s: Service is not headless" % tier)
    if tier in STATELESS:
        hpa = docs.get(("HorizontalPodAutoscaler", tier))
        check(hpa is not None, "%s: no HorizontalPodAutoscaler" % tier)
        if hpa is not None:
            check(hpa["spec"]["scaleTargetRef"]["name"] == tier, "%s: HPA targets another" % tier)
            check(hpa["spec"]["minReplicas"] <= hpa["spec"]["maxReplicas"], "%s: HPA min > max" % tier)

session = container("Deployment", "session")
if session is not None:
    env = {e["name"]: e.get("value") for e in session.get("env", [])}
    check(env.get("TTR_SESSION_STORE") == "redis", "session: TTR_SESSION_STORE is not redis")
    check(env.get("TTR_SESSION_REDIS_ADDRESS", "").startswith("redis:"),
          "session: TTR_SESSION_REDIS_ADDRESS does not point at the redis Service")
    for tier in STATELESS:
        check(env.get("TTR_%s_ADDRESS" % tier.upper(), "").endswith("%s:50051" % tier),
              "session: TTR_%s_ADDRESS does not name the %s Service" % (tier.upper(), tier))
redis = container("StatefulSet", "redis")
check(redis is not None and "limits" in redis.get("resources", {}), "redis: no StatefulSet with limits")
check(("Service", "redis") in docs, "redis: no Service")
redis_args = " ".join(str(a) for a in (redis or {}).get("args", []))
check("--appendonly yes" in redis_args, "redis: no append-only file (sessions would not survive a restart)")
check("--maxmemory-policy noeviction" in redis_args,
      "redis: a maxmemory policy other than noeviction drops live sessions silently")
config = docs.get(("ConfigMap", "ttr-common"))
check(config is not None and all(isinstance(v, str) for v in config.get("data", {}).values()),
      "config.yaml: ConfigMap ttr-common missing or has non-string values")

if problems:
    print("deploy/k8s problems:\n  " + "\n  ".join(problems))
    sys.exit(1)
print("deploy/k8s: %d files, %d objects parse and pass the checks" % (len(files), len(docs)))
