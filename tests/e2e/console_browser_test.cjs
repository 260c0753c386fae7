// The operator console in a real headless browser (Debian's chromium driven by
// puppeteer-core): starts a ttr-stack with --console on free ports, plays the demo
// conversation data/demo/1-two-cups.json with ttr-client, opens the console, and
// checks that the session, its candidates and the chosen object appear and that
// the scene canvas is drawn. Saves a screenshot to <build>/console-screenshot.png.
// Run by console_browser_test.sh (which finds chromium and puppeteer-core).
"use strict";
const { spawn, execFileSync } = require("child_process");
const path = require("path");

const BIN = process.env.TTR_BIN_DIR || "build/bin";
const BUILD = process.env.TTR_BUILD_DIR || "build";
const CHROMIUM = process.env.TTR_CHROMIUM || "/usr/bin/chromium";
const puppeteer = require(path.resolve(BUILD, "console-test/node_modules/puppeteer-core"));

let passed = 0;
let failed = 0;
function check(name, ok, detail) {
  if (ok) { passed++; console.log("ok   " + name); }
  else { failed++; console.log("FAIL " + name + (detail ? ": " + detail : "")); }
}

// Starts ttr-stack and resolves with its gRPC and console ports once it serves.
function startStack() {
  const child = spawn(path.join(BIN, "ttr-stack"),
    ["--address=127.0.0.1:0", "--metrics_address=127.0.0.1:0", "--console"],
    { stdio: ["ignore", "pipe", "pipe"] });
  return new Promise((resolve, reject) => {
    let log = "";
    const timeout = setTimeout(() => reject(new Error("ttr-stack did not start:\n" + log)), 60000);
    const onData = (chunk) => {
      log += chunk;
      const grpc = /ttr-stack listening on 127\.0\.0\.1:(\d+)/.exec(log);
      const web = /console at \/console\/ on the metrics listener, port (\d+)/.exec(log);
      if (grpc && web) {
        clearTimeout(timeout);
        resolve({ child, grpcPort: Number(grpc[1]), webPort: Number(web[1]) });
      }
    };
    child.stdout.on("data", onData);
    child.stderr.on("data", onData);
    child.on("exit", (code) => reject(new Error("ttr-stack exited with " + code + ":\n" + log)));
  });
}

function stop(child) {
  return new Promise((resolve) => {
    if (child.exitCode !== null) return resolve();
    child.removeAllListeners("exit");
    child.on("exit", () => resolve());
    process.kill(child.pid, "SIGTERM");
  });
}

async function main() {
  const stack = await startStack();
  let browser = null;
  try {
    const chat = execFileSync(path.join(BIN, "ttr-client"),
      ["converse", "--address=127.0.0.1:" + stack.grpcPort, "--script=data/demo/1-two-cups.json"],
      { encoding: "utf8" });
    console.log(chat.trim());
    check("the demo conversation ran", /robot:/.test(chat));

    browser = await puppeteer.launch({
      executablePath: CHROMIUM,
      headless: true,
      args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage", "--font-render-hinting=none"],
    });
    const page = await browser.newPage();
    await page.setViewport({ width: 1440, height: 960 });
    const errors = [];
    page.on("pageerror", (e) => errors.push(String(e)));
    await page.goto("http://127.0.0.1:" + stack.webPort + "/console/", { waitUntil: "load" });

    await page.waitForSelector('#sessions tr[data-robot="demo-1"]', { timeout: 10000 });
    const row = await page.$eval('#sessions tr[data-robot="demo-1"]', (r) => r.innerText);
    check("the sessions list shows demo-1 as grounded at turn 3",
          /grounded/.test(row) && /\b3\b/.test(row), row);

    await page.click('#sessions tr[data-robot="demo-1"]');
    await page.waitForSelector('body[data-session="demo-1"]', { timeout: 10000 });
    const candidates = await page.$$eval("#candidates tbody tr", (rows) => rows.map((r) => r.innerText));
    check("two candidate cups are listed", candidates.length === 2 &&
          candidates.some((c) => /red/.test(c)) && candidates.some((c) => /white/.test(c)),
          JSON.stringify(candidates));
    const chosen = await page.$$eval("#candidates tr.chosen", (rows) => rows.map((r) => r.innerText));
    check("the white cup is marked chosen", chosen.length === 1 && /white/.test(chosen[0]),
          JSON.stringify(chosen));
    const turns = await page.$$eval("#history li", (items) => items.map((i) => i.innerText));
    check("the history has the three turns", turns.length === 3 &&
          /bring me the cup/.test(turns[0]) && /the white one/.test(turns[2]), JSON.stringify(turns));
    const trace = await page.$$eval("#trace tbody tr", (rows) => rows.length);
    check("the grounding trace is shown", trace > 0, String(trace));

    // The canvas shows the candidates' colours and the chosen object's green.
    const pixels = await page.$eval("#scene", (canvas) => {
      const data = canvas.getContext("2d").getImageData(0, 0, canvas.width, canvas.height).data;
      const near = (i, r, g, b) => Math.abs(data[i] - r) + Math.abs(data[i + 1] - g) + Math.abs(data[i + 2] - b) < 40;
      let orange = 0, blue = 0, green = 0;
      for (let i = 0; i < data.length; i += 4) {
        if (near(i, 0xe8, 0x59, 0x0c)) orange++;
        if (near(i, 0x1c, 0x7e, 0xd6)) blue++;
        if (near(i, 0x40, 0xc0, 0x57)) green++;
      }
      return { orange, blue, green, drawn: Number(canvas.dataset.drawn || 0) };
    });
    check("the scene canvas is drawn (regions, two candidates, the chosen object)",
          pixels.drawn === 5 + 2 + 1 && pixels.orange > 100 && pixels.blue > 100 && pixels.green > 100,
          JSON.stringify(pixels));
    check("the page raised no script error", errors.length === 0, errors.join("; "));

    const shot = path.resolve(BUILD, "console-screenshot.png");
    await page.screenshot({ path: shot, fullPage: true });
    console.log("screenshot: " + shot);
  } finally {
    if (browser) await browser.close();
    await stop(stack.child);
  }
}

main().then(() => {
  console.log(passed + " passed, " + failed + " failed");
  process.exit(failed === 0 ? 0 : 1);
}, (e) => {
  console.log("FAIL " + (e && e.stack ? e.stack : e));
  console.log(passed + " passed, " + (failed + 1) + " failed");
  process.exit(1);
});
