#!/usr/bin/env bash
# page_check.sh: loads a self-contained HTML page in headless Chromium and checks it.
#
# Usage: page_check.sh PAGE.html [--expect TEXT]... [--expect-selector CSS]...
#                      [--screenshot OUT.png] [--dump-dom OUT.html] [--self-contained]
#
# Checks, on file://ABS_PATH in Debian's /usr/bin/chromium (headless, as root, no network):
#   - no uncaught JavaScript exception (also unhandled promise rejections),
#   - no console.error / console.assert failure, no error entry in the browser log
#     (e.g. "Failed to load resource", CSP violations),
#   - no failed resource load (img, script, css, fetch, ... e.g. a missing file), no renderer crash,
#   - each --expect TEXT is in the page's rendered text after its scripts ran
#     (document.documentElement.innerText; whitespace runs count as one space, so "alpha 3"
#     matches two neighbouring table cells); text that is only in hidden elements does not count,
#   - each --expect-selector matches an element (any CSS selector, by document.querySelector),
#   - with --self-contained: the page requests nothing but itself and data:/blob: URLs.
# Texts and selectors are read in the loaded page; nothing is written into it.
# --screenshot writes a full-page PNG (1280 px wide, 2000 px window); --dump-dom writes the DOM
# after scripts ran. The page is given PAGE_CHECK_SETTLE_MS (default 500) after its load event.
#
# How: Chromium is driven over --remote-debugging-pipe (Chrome DevTools Protocol, NUL-separated
# JSON on fds 3/4) by the python3 client below (standard library only). Chromium's stderr log is
# not used: this version logs console.log and console.error alike (INFO:CONSOLE) and no failed
# loads at all. Its profile, config and crash reports go to a mktemp folder, removed at the end.
# The check ends by itself: the client gives up after PAGE_CHECK_TIMEOUT_S (default 45, at most
# 55), `timeout` stops it at 60 s. Chromium runs in a process group of its own; it and its crashpad
# handlers are ended by their pids / group id (never by name) when done or on a hang.
#
# Prints a one-line verdict (last line; problems on the lines before it).
# Exit: 0 pass, 1 problem found, 2 bad usage (e.g. missing file), 77 chromium or python3 missing.
set -u

usage() {
  echo "usage: $0 PAGE.html [--expect TEXT]... [--expect-selector CSS]... [--screenshot OUT.png] [--dump-dom OUT.html] [--self-contained]" >&2
  exit 2
}

page=""
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --expect|--expect-selector|--screenshot|--dump-dom)
      [ $# -ge 2 ] || { echo "page_check: $1 needs a value" >&2; usage; }
      [ -n "$2" ] || { echo "page_check: $1 needs a non-empty value" >&2; usage; }
      case "$1" in
        --screenshot|--dump-dom)
          d=$(dirname -- "$2")
          [ -d "$d" ] || { echo "page_check: $1 $2: folder $d does not exist" >&2; exit 2; } ;;
      esac
      args+=("$1" "$2"); shift 2 ;;
    --self-contained) args+=("$1"); shift ;;
    -h|--help) usage ;;
    -*) echo "page_check: unknown option $1" >&2; usage ;;
    *)
      [ -z "$page" ] || { echo "page_check: only one page, got $page and $1" >&2; usage; }
      page=$1; shift ;;
  esac
done
[ -n "$page" ] || usage
[ -f "$page" ] || { echo "page_check: $page: no such file" >&2; exit 2; }
[ -r "$page" ] || { echo "page_check: $page: not readable" >&2; exit 2; }

chromium=${PAGE_CHECK_CHROMIUM:-/usr/bin/chromium}
[ -x "$chromium" ] || { echo "page_check: SKIP: $chromium not installed (apt-get install chromium)"; exit 77; }
python=/usr/bin/python3  # Debian's (standard library only); else the first on PATH
[ -x "$python" ] || python=$(command -v python3) || { echo "page_check: SKIP: python3 not found"; exit 77; }

abs=$(cd -- "$(dirname -- "$page")" && pwd -P)/$(basename -- "$page")
work=$(mktemp -d "${TMPDIR:-/tmp}/page_check.XXXXXX") || exit 1
# shellcheck disable=SC2317  # (called by the trap)
cleanup() {
  # Chromium's process group, if anything of it is left (the client records its id; normally it
  # ends them all itself; zombies waiting for init are harmless).
  if [ -s "$work/pgid" ]; then
    pg=$(cat "$work/pgid")
    if [ "$pg" -gt 1 ] 2>/dev/null && kill -0 -- "-$pg" 2>/dev/null; then
      kill -KILL -- "-$pg" 2>/dev/null
    fi
    # Its crashpad handlers (in sessions of their own), known by their database in $work/config,
    # unless the client saw all of chromium end.
    if [ ! -e "$work/ended" ]; then
      for p in /proc/[0-9]*; do
        mapfile -d "" cmd 2>/dev/null < "$p/cmdline" || continue
        case "${cmd[*]}" in *"$work/config/"*) kill -KILL "${p#/proc/}" 2>/dev/null ;; esac
      done
    fi
  fi
  rm -rf -- "$work"
}
trap cleanup EXIT
trap 'exit 1' INT TERM HUP

cat > "$work/client.py" <<'PY'
import base64, fcntl, json, os, re, select, signal, subprocess, sys, time, urllib.parse

chromium, page, work = sys.argv[1:4]
expects, selectors, screenshot, dump_dom, self_contained = [], [], None, None, False
rest = sys.argv[4:]
i = 0
while i < len(rest):
    opt = rest[i]
    if opt == "--self-contained":
        self_contained = True; i += 1; continue
    val = rest[i + 1]; i += 2
    if opt == "--expect": expects.append(val)
    elif opt == "--expect-selector": selectors.append(val)
    elif opt == "--screenshot": screenshot = val
    elif opt == "--dump-dom": dump_dom = val

name = os.path.basename(page)
page_url = "file://" + urllib.parse.quote(page)
t0 = time.monotonic()
deadline = t0 + min(float(os.environ.get("PAGE_CHECK_TIMEOUT_S", "45")), 55.0)
settle = float(os.environ.get("PAGE_CHECK_SETTLE_MS", "500")) / 1000.0
proc = None

def left_over(pg):
    """Live (not zombie) pids of chromium's process group pg, and of its crashpad handlers (they
    leave the group; they are known by their database in our folder, as the other processes of
    this chromium by our --user-data-dir)."""
    ours = (os.path.join(work, "config") + "/").encode(), ("--user-data-dir=" + work + "/").encode()
    pids = []
    for d in os.listdir("/proc"):
        if not d.isdigit() or int(d) == os.getpid(): continue
        try:
            with open(f"/proc/{d}/stat") as f: st = f.read()
            with open(f"/proc/{d}/cmdline", "rb") as f: cmd = f.read()
        except OSError: continue
        fields = st[st.rindex(")") + 2:].split()  # state ppid pgrp ...
        if fields[0] != "Z" and (int(fields[2]) == pg or any(o in cmd for o in ours)):
            pids.append(int(d))
    return pids

def end_chromium():
    global proc
    if proc is None: return
    p, proc = proc, None
    try: os.write(cmd_w, json.dumps({"id": 999999, "method": "Browser.close"}).encode() + b"\0")
    except OSError: pass
    for sig in (None, signal.SIGTERM, signal.SIGKILL):
        for pid in (left_over(p.pid) if sig else []):
            try: os.kill(pid, sig)
            except ProcessLookupError: pass
        for _ in range(30):
            p.poll()
            if not left_over(p.pid):
                open(os.path.join(work, "ended"), "w").close()
                return
            time.sleep(0.1)

def verdict(code, problems, what=""):
    end_chromium()
    for p in problems: print("  " + p)
    dt = time.monotonic() - t0
    if code == 0:
        print(f"page_check: PASS {name}: loaded without errors{what} ({dt:.1f} s)")
    else:
        print(f"page_check: FAIL {name}: {len(problems)} problem(s) ({dt:.1f} s)")
    sys.stdout.flush()
    os._exit(code)

def on_signal(signum, frame):
    verdict(1, ["stopped by signal %d (the 60 s timeout, or interrupted): the page or chromium hangs"
                % signum])
for s in (signal.SIGTERM, signal.SIGINT, signal.SIGHUP):
    signal.signal(s, on_signal)

# Pipes: we write commands on cmd_w (chromium's fd 3), read replies and events on ev_r (its fd 4).
def high_fd(fd):  # above 4, so that dup2 onto 3 and 4 never is a no-op that keeps CLOEXEC
    hi = fcntl.fcntl(fd, fcntl.F_DUPFD_CLOEXEC, 10); os.close(fd); return hi
cmd_r, cmd_w = map(high_fd, os.pipe())
ev_r, ev_w = map(high_fd, os.pipe())
def child_fds():
    os.dup2(cmd_r, 3); os.dup2(ev_w, 4)  # dup2 makes them inheritable; the originals are CLOEXEC
flags = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync",
         "--disable-default-apps", "--disable-extensions", "--disable-breakpad", "--mute-audio", "--hide-scrollbars",
         "--user-data-dir=" + os.path.join(work, "profile"), "--window-size=1280,2000",
         "--remote-debugging-pipe", "about:blank"]
log = open(os.path.join(work, "chromium.log"), "wb")
try:
    # Its config and cache (crash reports too) in our folder, not in $HOME.
    env = dict(os.environ, XDG_CONFIG_HOME=os.path.join(work, "config"),
               XDG_CACHE_HOME=os.path.join(work, "cache"))
    proc = subprocess.Popen([chromium] + flags, stdin=subprocess.DEVNULL, stdout=log, stderr=log,
                            env=env, close_fds=False, preexec_fn=child_fds, start_new_session=True)
except OSError as e:
    verdict(1, [f"cannot start {chromium}: {e}"])
with open(os.path.join(work, "pgid"), "w") as f: f.write(str(proc.pid))
os.close(cmd_r); os.close(ev_w)

def chromium_log_tail():
    try:
        with open(os.path.join(work, "chromium.log"), "rb") as f:
            lines = f.read().decode("utf-8", "replace").splitlines()
        lines = [l for l in lines if "dbus" not in l and "unexpected operator" not in l]
        return ["chromium: " + l for l in lines[-8:]]
    except OSError:
        return []

buf = b""
next_id = 0
events = []        # (method, params) in order of arrival
requests = {}      # requestId -> url
loaded = False
def pump(timeout):
    """Reads what chromium sent within timeout seconds; returns the decoded messages."""
    global buf
    out = []
    r, _, _ = select.select([ev_r], [], [], max(0.0, timeout))
    if r:
        data = os.read(ev_r, 1 << 20)
        if not data:
            verdict(1, ["chromium ended unexpectedly (exit %s)" % proc.poll()] + chromium_log_tail())
        buf += data
        while b"\0" in buf:
            msg, buf = buf.split(b"\0", 1)
            out.append(json.loads(msg))
    return out

def handle(msg):
    global loaded
    if "method" in msg:
        m, p = msg["method"], msg.get("params", {})
        if m == "Network.requestWillBeSent":
            requests[p["requestId"]] = p["request"]["url"]
        if m == "Page.loadEventFired":
            loaded = True
        events.append((m, p))

def send(method, params=None, session=None, wait=True):
    global next_id
    next_id += 1
    msg = {"id": next_id, "method": method, "params": params or {}}
    if session: msg["sessionId"] = session
    os.write(cmd_w, json.dumps(msg).encode() + b"\0")
    if not wait: return None
    my = next_id
    while True:
        if time.monotonic() > deadline:
            verdict(1, [f"timed out waiting for chromium ({method})"] + chromium_log_tail())
        for m in pump(deadline - time.monotonic()):
            if m.get("id") == my:
                if "error" in m:
                    raise RuntimeError(f"{method}: {m['error'].get('message')}")
                return m.get("result", {})
            handle(m)

try:
    target = send("Target.createTarget", {"url": "about:blank"})["targetId"]
    sess = send("Target.attachToTarget", {"targetId": target, "flatten": True})["sessionId"]
    for dom in ("Runtime.enable", "Log.enable", "Network.enable", "Page.enable", "Inspector.enable"):
        send(dom, session=sess)
    nav = send("Page.navigate", {"url": page_url}, session=sess)
    if nav.get("errorText"):
        verdict(1, [f"navigation to {page_url} failed: {nav['errorText']}"])
    # Load event, then a settle time for timers and late loads (restarted by each new request).
    quiet_until = None
    while True:
        now = time.monotonic()
        if now > deadline:
            break
        if loaded and quiet_until is None:
            quiet_until = now + settle
        if quiet_until is not None and now >= quiet_until:
            break
        wait = (quiet_until - now) if quiet_until is not None else (deadline - now)
        for m in pump(min(wait, 0.25)):
            handle(m)
            if quiet_until is not None and m.get("method") == "Network.requestWillBeSent":
                quiet_until = time.monotonic() + settle
    if not loaded:
        verdict(1, ["timed out: the page's load event did not fire within %.0f s"
                    % (deadline - t0)])

    # Everything is read in the page (nothing is written into it).
    js = """(() => {
      const norm = s => (s || '').replace(/[\\s\\u00a0]+/g, ' ').trim();
      const r = {text: norm(document.documentElement.innerText),
                 all: norm(document.documentElement.textContent), sel: []};
      for (const s of %s) {
        try { r.sel.push(document.querySelector(s) ? 1 : 0); } catch (e) { r.sel.push(-1); }
      }
      if (%s) r.dom = (document.doctype ? new XMLSerializer().serializeToString(document.doctype) + '\\n' : '')
                      + document.documentElement.outerHTML;
      return r; })()""" % (json.dumps(selectors), "true" if dump_dom else "false")
    res = send("Runtime.evaluate", {"expression": js, "returnByValue": True}, session=sess)
    if "exceptionDetails" in res:
        verdict(1, ["cannot read the page: " + json.dumps(res["exceptionDetails"])[:300]])
    val = res["result"]["value"]
    if screenshot:
        m = send("Page.getLayoutMetrics", session=sess)
        size = m.get("cssContentSize") or m.get("contentSize")
        h = min(max(int(size["height"] + 0.999), 1), 16384)
        w = max(int(size["width"] + 0.999), 1280)
        shot = send("Page.captureScreenshot", {"format": "png", "captureBeyondViewport": True,
                    "clip": {"x": 0, "y": 0, "width": w, "height": h, "scale": 1}}, session=sess)
        with open(screenshot, "wb") as f:
            f.write(base64.b64decode(shot["data"]))
    for m in pump(0.05):  # anything that came with the last replies
        handle(m)
except RuntimeError as e:
    verdict(1, [f"chromium protocol error: {e}"] + chromium_log_tail())

def where(url, line):
    if not url: return ""
    u = name if url == page_url else url
    return f" ({u}:{line + 1})" if line is not None and line >= 0 else f" ({u})"

def remote_str(o):
    if "value" in o: return o["value"] if isinstance(o["value"], str) else json.dumps(o["value"])
    return o.get("description") or o.get("unserializableValue") or o.get("type", "?")

problems = []
failed_urls = set()
for m, p in events:
    if m == "Runtime.exceptionThrown":
        d = p["exceptionDetails"]
        exc = d.get("exception")
        text = d.get("text", "")  # "Uncaught", "Uncaught (in promise) Error: ..."
        desc = exc.get("description", "").split("\n")[0] if exc else ""
        if desc and desc not in text: text += " " + desc
        problems.append("JavaScript exception: " + text + where(d.get("url"), d.get("lineNumber")))
    elif m == "Runtime.consoleAPICalled" and p["type"] in ("error", "assert"):
        msg = " ".join(remote_str(a) for a in p.get("args", []))
        fr = (p.get("stackTrace") or {}).get("callFrames") or [{}]
        problems.append(f"console.{p['type']}: {msg}" + where(fr[0].get("url"), fr[0].get("lineNumber")))
    elif m == "Log.entryAdded" and p["entry"]["level"] == "error":
        e = p["entry"]
        if e.get("source") == "network" and e.get("url") in failed_urls:
            continue  # same failure as the Network.loadingFailed below
        problems.append(f"browser log ({e.get('source')}): {e.get('text')}"
                        + (where(e.get("url"), e.get("lineNumber")) if e.get("url") else ""))
        if e.get("source") == "network": failed_urls.add(e.get("url"))
    elif m == "Network.loadingFailed" and not p.get("canceled"):
        u = requests.get(p["requestId"], "?")
        if u in failed_urls: continue
        failed_urls.add(u)
        problems.append(f"failed to load {u}: {p.get('errorText')}"
                        + (f" (blocked: {p['blockedReason']})" if p.get("blockedReason") else ""))
    elif m == "Network.responseReceived" and p["response"].get("status", 200) >= 400:
        u = p["response"]["url"]
        if u not in failed_urls:
            failed_urls.add(u)
            problems.append(f"failed to load {u}: HTTP {p['response']['status']}")
    elif m == "Inspector.targetCrashed":
        problems.append("the page's renderer crashed")
if self_contained:
    for u in sorted(set(requests.values())):
        if u != page_url and not u.startswith(("data:", "blob:", "about:")):
            problems.append(f"not self-contained: the page requests {u}")

bad_usage = []
for t in expects:
    nt = re.sub(r"[\s\u00a0]+", " ", t).strip()
    if nt in val["text"]: continue
    if nt in val["all"]: problems.append(f"expected text is in the DOM but not shown: {t!r}")
    else: problems.append(f"expected text not found: {t!r}")
for s, ok in zip(selectors, val["sel"]):
    if ok == 1: continue
    if ok == -1: bad_usage.append(f"page_check: --expect-selector {s!r} is not a valid CSS selector")
    else: problems.append(f"no element matches selector {s!r}")
if dump_dom:
    with open(dump_dom, "w", encoding="utf-8") as f: f.write(val["dom"])
if bad_usage:
    end_chromium()
    for b in bad_usage: print(b, file=sys.stderr)
    os._exit(2)
what = ""
if expects or selectors:
    what = f", {len(expects)} text(s) and {len(selectors)} selector(s) found"
if screenshot: what += f", screenshot {screenshot}"
verdict(1 if problems else 0, problems, what)
PY
# Inside 60 s: then TERM lets the client end chromium (its verdict: stopped), KILL 5 s later if it
# does not (cleanup then ends chromium's group). In the background, so that a TERM/INT sent to this
# script is passed on at once (timeout forwards it to the client).
timeout --preserve-status -s TERM -k 5 60 \
  "$python" "$work/client.py" "$chromium" "$abs" "$work" "${args[@]}" </dev/null &
client=$!
trap 'kill -TERM "$client" 2>/dev/null; wait "$client"; exit 1' INT TERM HUP
wait "$client"
rc=$?
if [ $rc -gt 2 ] && [ $rc -ne 77 ]; then
  echo "page_check: FAIL $(basename -- "$page"): the check was ended (status $rc) before its verdict"
  exit 1
fi
exit $rc
