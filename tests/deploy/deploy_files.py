"""The command lines of deploy/: every Kubernetes manifest, the compose file, the
systemd units and the Containerfile, read as an operator's tools would read them, with
what each command needs around it (environment, the files mounted into it), so that
the tests can run each one against the shipped binaries."""

import dataclasses
import json
import os
import re
import shlex

import yaml

DEPLOY = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "deploy")
DEPLOY = os.path.normpath(DEPLOY)

# Where the files of build-images.sh's context come from (it copies these).
IMAGE_CONTEXT_SOURCES = {
    "cyclonedds-loopback.xml": os.path.join(DEPLOY, "dds", "cyclonedds-loopback.xml"),
    "server.json": os.path.join(DEPLOY, "containers", "server.json"),
}

# The install layout that the systemd units' comments describe.
SYSTEMD_INSTALL = {
    "/etc/microdex/server.json": os.path.join(DEPLOY, "server.example.json"),
    "/etc/microdex/cyclonedds.xml": os.path.join(DEPLOY, "dds", "cyclonedds-loopback.xml"),
}


@dataclasses.dataclass
class Mount:
    """A path inside the container (or unit) and where its content comes from."""
    target: str
    source: str | None = None    # a host file or directory; None with `content`
    content: dict | None = None  # a ConfigMap's files: name -> text
    sub_path: str | None = None  # one file of `content`
    secret: bool = False         # a Secret: mounted only where it runs
    scratch: bool = False        # emptyDir, a volume, a runtime directory
    in_image: bool = False       # a file of the image (COPY in the Containerfile)


@dataclasses.dataclass
class CommandLine:
    """One command of a deployment file."""
    where: str                   # "k8s/server-deployment.yaml: Deployment microdex-server, probe"
    argv: list
    env: dict = dataclasses.field(default_factory=dict)
    mounts: list = dataclasses.field(default_factory=list)
    network: str = ""            # compose: the service whose network namespace it has


def _load_all(path):
    with open(path, encoding="utf-8") as f:
        return [doc for doc in yaml.safe_load_all(f) if doc is not None]


# ---- the Containerfile ------------------------------------------------------------------

def containerfile_stages(path=None):
    """{stage: {"entrypoint": [...], "cmd": [...], "healthcheck": [...], "env": {...},
    "copies": {target: context name}}}, each stage with what it inherits."""
    path = path or os.path.join(DEPLOY, "containers", "Containerfile")
    with open(path, encoding="utf-8") as f:
        text = f.read().replace("\\\n", " ")
    stages, current = {}, None
    for line in text.splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        word, _, rest = line.partition(" ")
        word = word.upper()
        if word == "FROM":
            parts = rest.split()
            name = parts[2] if len(parts) >= 3 and parts[1].upper() == "AS" else parts[0]
            parent = stages.get(parts[0])
            current = json.loads(json.dumps(parent)) if parent else {
                "entrypoint": [], "cmd": [], "healthcheck": [], "env": {}, "copies": {}}
            stages[name] = current
        elif word == "ENTRYPOINT":
            current["entrypoint"] = json.loads(rest)
            current["cmd"] = []
        elif word == "CMD":
            current["cmd"] = json.loads(rest)
        elif word == "HEALTHCHECK":
            current["healthcheck"] = json.loads(rest[rest.index("CMD") + 3:])
        elif word == "ENV":
            key, _, value = rest.partition("=")
            current["env"][key] = value
        elif word == "COPY":
            source, target = rest.split()
            if not source.endswith("/"):
                current["copies"][target] = source
    return stages


def image_stage(image):
    """The Containerfile stage of an image name ("localhost/microdex-server:latest")."""
    name = image.split("/")[-1].split(":")[0]
    if not name.startswith("microdex-"):
        raise ValueError(f"image '{image}' is not one of the microdex images")
    stage = name[len("microdex-"):]
    stages = containerfile_stages()
    if stage not in stages:
        raise ValueError(f"image '{image}': no stage '{stage}' in the Containerfile")
    return stages[stage]


def image_mounts(stage):
    """The files that the image carries (COPY), as mounts."""
    return [Mount(target, source=IMAGE_CONTEXT_SOURCES[name], in_image=True)
            for target, name in stage["copies"].items() if name in IMAGE_CONTEXT_SOURCES]


def containerfile_commands():
    out = []
    for name, stage in containerfile_stages().items():
        where = f"containers/Containerfile: stage {name}"
        mounts = image_mounts(stage) + [Mount("/run/microdex", scratch=True),
                                        Mount("/var/cache/microdex", scratch=True)]
        if stage["entrypoint"]:
            out.append(CommandLine(where, stage["entrypoint"] + stage["cmd"], dict(stage["env"]), mounts))
        if stage["healthcheck"]:
            out.append(CommandLine(where + ", HEALTHCHECK", stage["healthcheck"], dict(stage["env"]), mounts))
    return out


# ---- Kubernetes ---------------------------------------------------------------------------

def k8s_documents():
    folder = os.path.join(DEPLOY, "k8s")
    return {name: _load_all(os.path.join(folder, name))
            for name in sorted(os.listdir(folder)) if name.endswith(".yaml")}


def _expand(value, env):
    """Kubernetes' $(VAR) expansion of command and args."""
    return re.sub(r"\$\(([A-Za-z_][A-Za-z0-9_]*)\)", lambda m: env.get(m.group(1), m.group(0)), value)


def k8s_commands(documents=None):
    documents = documents or k8s_documents()
    config_maps = {doc["metadata"]["name"]: doc.get("data", {})
                   for docs in documents.values() for doc in docs if doc.get("kind") == "ConfigMap"}
    out = []
    for file, docs in documents.items():
        for doc in docs:
            kind = doc.get("kind")
            if kind not in ("Deployment", "StatefulSet", "Job"):
                continue
            spec = doc["spec"]
            pod = spec["template"]["spec"]
            # An Indexed Job's pods: one command line per completion index.
            indices = range(spec.get("completions", 1)) if spec.get("completionMode") == "Indexed" else [None]
            volumes = {v["name"]: v for v in pod.get("volumes", [])}
            for claim in spec.get("volumeClaimTemplates", []):
                volumes[claim["metadata"]["name"]] = {"emptyDir": {}}
            for container in pod.get("containers", []) + pod.get("initContainers", []):
                stage = image_stage(container["image"])
                mounts = image_mounts(stage)
                for m in container.get("volumeMounts", []):
                    volume = volumes[m["name"]]
                    if "configMap" in volume:
                        name = volume["configMap"]["name"]
                        if name not in config_maps:
                            raise ValueError(f"{file}: ConfigMap '{name}' is in no manifest")
                        mounts.append(Mount(m["mountPath"], content=config_maps[name], sub_path=m.get("subPath")))
                    elif "secret" in volume:
                        mounts.append(Mount(m["mountPath"], secret=True))
                    else:
                        mounts.append(Mount(m["mountPath"], scratch=True))
                base_env = dict(stage["env"])
                base_env.update({e["name"]: e.get("value", "") for e in container.get("env", [])})
                main = container.get("command") or stage["entrypoint"]
                main = main + (container.get("args") if "args" in container else
                               ([] if "command" in container else stage["cmd"]))
                probes = [(p, container[p]["exec"]["command"]) for p in
                          ("startupProbe", "readinessProbe", "livenessProbe")
                          if "exec" in container.get(p, {})]
                for index in indices:
                    env = dict(base_env)
                    suffix = ""
                    if index is not None:
                        env["JOB_COMPLETION_INDEX"] = str(index)
                        suffix = f", index {index}"
                    where = f"k8s/{file}: {kind} {doc['metadata']['name']}, container {container['name']}"
                    out.append(CommandLine(where + suffix, [_expand(a, env) for a in main], env, mounts))
                    if index in (None, 0):
                        for probe, argv in probes:
                            out.append(CommandLine(f"{where}, {probe}", argv, env, mounts))
    return out


# ---- compose ------------------------------------------------------------------------------

def compose_file():
    return _load_all(os.path.join(DEPLOY, "compose.yaml"))[0]


def compose_commands(compose=None):
    compose = compose or compose_file()
    secrets = compose.get("secrets", {})
    out = []
    for name, service in compose["services"].items():
        where = f"compose.yaml: service {name}"
        stage = image_stage(service["image"])
        mounts = image_mounts(stage)
        for volume in service.get("volumes", []):
            source, target = volume.split(":")[:2]
            if source.startswith("."):
                mounts.append(Mount(target, source=os.path.normpath(os.path.join(DEPLOY, source))))
            else:
                mounts.append(Mount(target, scratch=True))
        for secret in service.get("secrets", []):
            if secret not in secrets:
                raise ValueError(f"{where}: secret '{secret}' is not declared")
            mounts.append(Mount(f"/run/secrets/{secret}", secret=True,
                                source=os.path.normpath(os.path.join(DEPLOY, secrets[secret]["file"]))))
        mounts.append(Mount("/run/microdex", scratch=True))
        env = dict(stage["env"])
        env.update(service.get("environment", {}))
        entrypoint = service.get("entrypoint", stage["entrypoint"])
        argv = entrypoint + service.get("command", stage["cmd"])
        network = service.get("network_mode", "")
        network = network[len("service:"):] if network.startswith("service:") else name
        out.append(CommandLine(where, argv, env, mounts, network))
        health = service.get("healthcheck", {}).get("test")
        if health:
            out.append(CommandLine(where + ", healthcheck", health[1:], env, mounts, network))
    return out


# ---- systemd ------------------------------------------------------------------------------

def unit_file(path):
    """{section: {key: [values]}} of a systemd unit."""
    sections, current = {}, None
    with open(path, encoding="utf-8") as f:
        for line in f:
            line = line.strip()
            if not line or line[0] in "#;":
                continue
            if line.startswith("["):
                current = sections.setdefault(line.strip("[]"), {})
            else:
                key, _, value = line.partition("=")
                current.setdefault(key.strip(), []).append(value.strip())
    return sections


def systemd_commands():
    folder = os.path.join(DEPLOY, "systemd")
    out = []
    for name in sorted(os.listdir(folder)):
        if not name.endswith(".service"):
            continue
        service = unit_file(os.path.join(folder, name))["Service"]
        env = dict(shlex.split(e)[0].split("=", 1) for e in service.get("Environment", []))
        mounts = [Mount(target, source=source) for target, source in SYSTEMD_INSTALL.items()]
        mounts += [Mount("/run/" + d, scratch=True) for d in service.get("RuntimeDirectory", [])]
        mounts += [Mount("/var/cache/" + d, scratch=True) for d in service.get("CacheDirectory", [])]
        for command in service.get("ExecStart", []):
            argv = shlex.split(command)
            argv[0] = os.path.basename(argv[0])
            out.append(CommandLine(f"systemd/{name}: ExecStart", argv, env, mounts))
    return out


def all_commands():
    return containerfile_commands() + k8s_commands() + compose_commands() + systemd_commands()
