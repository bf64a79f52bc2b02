"""cmake --install into a scratch prefix and the Debian package: the installed rotkey runs and
says its version and revision; its manual page renders with man; the bash and zsh completions complete
subcommands, options and their values; every option of every --help is in the manual page and
both completions; the .deb holds the files, depends on the libraries rotkey links, unpacks and
runs, and lintian finds nothing beyond the tags packaging/lintian-explained explains."""
import glob
import os
import re
import shutil
import subprocess

import pytest

BUILD = os.environ.get("ROTKEY_BUILD_DIR", "")
SOURCE = os.environ.get("ROTKEY_SOURCE_DIR", "")
pytestmark = pytest.mark.skipif(not BUILD, reason="ROTKEY_BUILD_DIR names the build (ctest sets it)")


def sh(*args, **kwargs):
    return subprocess.run(list(map(str, args)), capture_output=True, text=True, timeout=600, **kwargs)


@pytest.fixture(scope="module")
def prefix(tmp_path_factory):
    root = tmp_path_factory.mktemp("prefix")
    done = sh("cmake", "--install", BUILD, "--prefix", root)
    assert done.returncode == 0, done.stderr
    return root


def help_texts(rotkey):
    """Every command path's --help."""
    texts = {"": sh(rotkey, "--help").stdout}
    for command in ["convert", "resample", "inspect", "sample", "diff", "plot", "batch", "batch convert", "batch resample", "help"]:
        texts[command] = sh(rotkey, *command.split(), "--help").stdout
    return texts


def options_in(text):
    # Option names as CLI11 lists them: "  -o,--output TEXT", "  --fps FLOAT".
    return set(re.findall(r"^\s+((?:-\w|--[\w-]+)(?:,(?:-\w|--[\w-]+))*)", text, re.M))


def test_the_installed_files(prefix):
    for path in ["bin/rotkey", "share/man/man1/rotkey.1.gz", "share/bash-completion/completions/rotkey", "share/zsh/site-functions/_rotkey",
                 "share/doc/rotkey/README.md", "share/doc/rotkey/docs/conventions.md", "share/doc/rotkey/docs/cli.md", "share/doc/rotkey/docs/safety.md", "share/doc/rotkey/docs/benchmarks.md", "share/doc/rotkey/changelog.gz", "share/doc/rotkey/CHANGELOG.md"]:
        assert (prefix / path).is_file(), path


def test_version_says_the_revision(prefix):
    out = sh(prefix / "bin" / "rotkey", "--version")
    assert out.returncode == 0
    assert re.fullmatch(r"rotkey \d+\.\d+\.\d+ \(git ([0-9a-f]{12}(-dirty)?|unknown)\)\n", out.stdout), out.stdout
    version = re.search(r"project\(rotkey VERSION ([\d.]+)", open(os.path.join(SOURCE, "CMakeLists.txt")).read()).group(1)
    assert f"rotkey {version} " in out.stdout
    assert f"## {version}" in open(os.path.join(SOURCE, "CHANGELOG.md")).read()
    assert open(os.path.join(SOURCE, "packaging", "changelog")).readline().startswith(f"rotkey ({version}) ")
    head = sh("git", "-C", SOURCE, "rev-parse", "--short=12", "HEAD")
    if head.returncode == 0:
        assert head.stdout.strip() in out.stdout


def test_every_option_is_in_the_manual_and_the_completions(prefix):
    page = sh("man", "-l", prefix / "share/man/man1/rotkey.1.gz", env={**os.environ, "MANWIDTH": "100", "MAN_KEEP_FORMATTING": "0"})
    assert page.returncode == 0, page.stderr
    text = re.sub(r".\x08", "", page.stdout)
    bash = open(prefix / "share/bash-completion/completions/rotkey").read()
    zsh = open(prefix / "share/zsh/site-functions/_rotkey").read()
    for command, help_text in help_texts(prefix / "bin" / "rotkey").items():
        if command:
            assert f"rotkey {command}" in text, command
        for names in options_in(help_text):
            for name in names.split(","):
                assert re.search(rf"(?<![\w-]){re.escape(name)}(?![\w-])", text), (command, name)
                assert f" {name} " in bash or f" {name}\"" in bash or f"/{name}\"" in bash, (command, name)
                assert f" {name} " in zsh or f" {name};" in zsh or f"/{name}\"" in zsh, (command, name)


def complete(prefix, *words):
    """What bash offers for the last word, after sourcing the installed completion."""
    script = (f"source {prefix}/share/bash-completion/completions/rotkey; COMP_WORDS=({' '.join(words)}); "
              f"COMP_CWORD={len(words) - 1}; _rotkey; printf '%s\\n' \"${{COMPREPLY[@]}}\"; complete -p rotkey")
    out = sh("bash", "-c", script)
    assert out.returncode == 0, out.stderr
    lines = out.stdout.splitlines()
    assert lines[-1] == "complete -F _rotkey rotkey"
    return [line for line in lines[:-1] if line]


def test_bash_completes(prefix):
    assert complete(prefix, "rotkey", "res") == ["resample"]
    assert "--tolerance-distance" in complete(prefix, "rotkey", "resample", "in.glb", "--tol")
    assert complete(prefix, "rotkey", "convert", "x.json", "--rotation", "fi") == ["fixed"]
    assert complete(prefix, "rotkey", "plot", "x.glb", "--rotation", "m") == []  # plot draws no matrices
    assert complete(prefix, "rotkey", "batch", "re") == ["resample"]
    assert "--jobs" in complete(prefix, "rotkey", "batch", "--j")
    assert complete(prefix, "rotkey", "resample", "x.glb", "--fps", "") == []


def zsh_complete(prefix, *words):
    """What the zsh completion offers for the last of `words`: the function run as compinit
    would run it, with words and CURRENT set, and compadd, _describe and _files standing in for
    zsh's completion widgets (each offers the candidates that start with the word, as they do)."""
    quoted = " ".join("'" + w.replace("'", "'\\''") + "'" for w in words)
    script = f"""
compadd() {{ [[ $1 == -- ]] && shift; local w; for w in "$@"; do [[ $w == "$cur"* ]] && print -r -- $w; done; }}
_describe() {{ local w; for w in "${{(@P)2}}"; do w=${{w%%:*}}; [[ $w == "$cur"* ]] && print -r -- $w; done; }}
_files() {{ print -r -- '(files)'; }}
functions[_rotkey]=$(<{prefix / "share/zsh/site-functions/_rotkey"})
words=({quoted}); CURRENT={len(words)}
_rotkey
"""
    out = sh("zsh", "-f", "-c", script)
    assert out.returncode in (0, 1), out.stderr
    return out.stdout.split()


def test_zsh_completes(prefix):
    if not shutil.which("zsh"):
        pytest.skip("zsh is not installed")
    out = sh("zsh", "-n", prefix / "share/zsh/site-functions/_rotkey")
    assert out.returncode == 0, out.stderr
    assert zsh_complete(prefix, "rotkey", "res") == ["resample"]
    assert "--tolerance-distance" in zsh_complete(prefix, "rotkey", "resample", "in.glb", "--tol")
    assert zsh_complete(prefix, "rotkey", "resample", "in.glb", "--output-interpolation", "c") == ["cubicspline"]
    assert zsh_complete(prefix, "rotkey", "convert", "x.json", "--rotation", "fi") == ["fixed"]
    assert zsh_complete(prefix, "rotkey", "batch", "re") == ["resample"]
    assert zsh_complete(prefix, "rotkey", "resample", "-o", "") == ["(files)"]
    assert zsh_complete(prefix, "rotkey", "resample", "x.glb", "--fps", "") == []


@pytest.fixture(scope="module")
def package(tmp_path_factory):
    out = tmp_path_factory.mktemp("package")
    done = sh("bash", os.path.join(SOURCE, "scripts", "package.sh"), BUILD, out)
    assert done.returncode == 0, done.stdout + done.stderr
    debs = glob.glob(str(out / "rotkey_*_amd64.deb"))
    assert len(debs) == 1, os.listdir(out)
    return debs[0]


def test_the_debian_package(package, tmp_path):
    assert re.fullmatch(r"rotkey_\d+\.\d+\.\d+_amd64\.deb", os.path.basename(package))
    listing = sh("dpkg-deb", "-c", package).stdout
    for path in ["./usr/bin/rotkey", "./usr/share/man/man1/rotkey.1.gz", "./usr/share/bash-completion/completions/rotkey",
                 "./usr/share/zsh/vendor-completions/_rotkey", "./usr/share/doc/rotkey/copyright", "./usr/share/doc/rotkey/changelog.gz"]:
        assert path in listing, path
    depends = sh("dpkg-deb", "-f", package, "Depends").stdout
    for library in ["libtinygltf2d", "libmeshoptimizer2d", "libstdc++6", "libc6"]:
        assert library in depends, depends
    root = tmp_path / "root"
    assert sh("dpkg", "-x", package, root).returncode == 0
    out = sh(root / "usr/bin/rotkey", "--version")
    assert out.returncode == 0 and out.stdout.startswith("rotkey ")
    # What dpkg -i would do, with its Depends resolved from this Debian's archive.
    if os.geteuid() == 0 and shutil.which("apt-get"):
        simulated = sh("apt-get", "install", "--simulate", "-q", package)
        assert simulated.returncode == 0 and re.search(r"^Inst rotkey ", simulated.stdout, re.M), simulated.stdout + simulated.stderr


def test_lintian(package):
    if os.environ.get("ROTKEY_SANITIZE") == "ON":
        pytest.skip("a sanitizer build is not a release")
    if not shutil.which("lintian"):
        pytest.skip("lintian is not installed")
    out = sh("lintian", "--tag-display-limit", "0", "--suppress-tags-from-file", os.path.join(SOURCE, "packaging", "lintian-explained"), package)
    assert out.returncode == 0 and out.stdout.strip() == "", out.stdout + out.stderr
