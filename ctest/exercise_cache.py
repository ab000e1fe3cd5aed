"""The exercise tests' one way to ask a chapter for a worked answer: `CHAPTER --exercise all
--json` (or `--example all`) once per chapter, then each answer by its id, instead of one
program start per answer. The first answer asked of each kind is also asked alone
(`--exercise ID --json`), and both forms must give the same object."""
import json
import subprocess

_cache = {}


def run_json(exe, option, ident):
    """The JSON text `exe option ident --json` prints (option: --exercise or --example)."""
    key = (exe, option)
    if key not in _cache:
        out = subprocess.run([exe, option, "all", "--json"], capture_output=True, text=True, check=True).stdout
        _cache[key] = {j["id"]: j for j in json.loads(out)}
        one = subprocess.run([exe, option, ident, "--json"], capture_output=True, text=True, check=True).stdout
        assert json.loads(one) == _cache[key].get(ident), f"{option} {ident} alone differs from its entry in {option} all"
    if ident not in _cache[key]:
        raise KeyError(f"{exe} {option} all has no {ident}")
    return json.dumps(_cache[key][ident])
