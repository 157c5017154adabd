"""Runs the command lines of deploy_files on this host: the files mounted into a
container (ConfigMaps, bind mounts, image files, volumes) are laid out in a directory
of the test's own, and every path and address of the command, of its environment and
of the files it reads is rewritten to the host's."""

import os
import re
import subprocess

MICRODEX_BINARIES = ("microdex-server", "microdex-device", "microdex", "microdex-dashboard")


class Rewriter:
    """Replaces whole paths and addresses in one pass (so that a replacement is never
    rewritten again): "/etc/microdex" matches in "/etc/microdex/x.json", not in
    "/etc/microdex2" or "/var/etc/microdex"; "127.0.0.1:5005" does not match in "127.0.0.1:50051"."""

    def __init__(self, replacements):
        self.replacements = dict(replacements)
        if self.replacements:
            keys = sorted(self.replacements, key=len, reverse=True)
            # A path may follow "file://" (CYCLONEDDS_URI), never another path's characters.
            self.pattern = re.compile(r"(?:(?<=file://)|(?<![\w/.-]))(" + "|".join(map(re.escape, keys)) +
                                      r")(?![\w.-])")
        else:
            self.pattern = None

    def __call__(self, text):
        if self.pattern is None:
            return text
        return self.pattern.sub(lambda m: self.replacements[m.group(1)], text)


def lay_out(command, root, addresses=None, with_secrets=False):
    """Lays out the mounts of `command` under `root`; (argv, env) rewritten to them
    and to `addresses` ({container address: host address}). Secrets stay at their
    container paths (for --check-config=secrets-later) unless `with_secrets`."""
    os.makedirs(root, exist_ok=True)
    paths, files = {}, []
    for i, mount in enumerate(command.mounts):
        host = os.path.join(root, f"mount-{i}")
        if mount.secret and not (with_secrets and mount.source):
            continue
        if mount.secret:
            paths[mount.target] = mount.source
        elif mount.content is not None:
            os.makedirs(host, exist_ok=True)
            files += [(os.path.join(host, name), text) for name, text in mount.content.items()]
            paths[mount.target] = os.path.join(host, mount.sub_path) if mount.sub_path else host
        elif mount.scratch:
            os.makedirs(host, exist_ok=True)
            paths[mount.target] = host
        elif os.path.isdir(mount.source):
            paths[mount.target] = mount.source
        else:
            with open(mount.source, encoding="utf-8") as f:
                files.append((host, f.read()))
            paths[mount.target] = host
    rewrite = Rewriter({**paths, **(addresses or {})})
    for path, text in files:
        with open(path, "w", encoding="utf-8") as f:
            f.write(rewrite(text))
    argv = [rewrite(a) for a in command.argv]
    env = {k: rewrite(v) for k, v in command.env.items()}
    return argv, env


def binary_of(argv, binaries):
    """The host binary of a command (`binaries`: name -> path or None), or None when it
    is not one of microdex's."""
    name = os.path.basename(argv[0])
    return binaries.get(name) if name in MICRODEX_BINARIES else None


def run_check_config(command, binaries, root):
    """Runs `command` with --check-config=secrets-later; (exit status, output)."""
    argv, env = lay_out(command, root)
    binary = binary_of(argv, binaries)
    full_env = {**os.environ, **env}
    result = subprocess.run([binary] + argv[1:] + ["--check-config=secrets-later"], env=full_env,
                            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=120)
    return result.returncode, result.stdout
