// Open an MCAP in the prebuilt Foxglove Studio (npm @foxglove/studio-base@1.48.0) in headless
// Debian chromium and save a PNG screenshot.
// usage: node shot.js MCAP_PATH OUT_PNG [SEEK_SECONDS] [LAYOUT_JSON]
const { chromium } = require("playwright-core");
const { spawn } = require("child_process");
const fs = require("fs"), path = require("path"), os = require("os");
const [mcap, out, seek = "", layout = path.join(__dirname, "../../docs/foxglove/layout.json")] = process.argv.slice(2);
if (!mcap || !out) { console.error("usage: node shot.js MCAP OUT.png [SEEK_S] [LAYOUT.json]"); process.exit(2); }
const port = 8765 + Math.floor(Math.random() * 1000);
(async () => {
  const dataDir = path.dirname(path.resolve(mcap));
  const srv = spawn(process.execPath, [path.join(__dirname, "server.js"), String(port)],
    { env: { ...process.env, DATA_DIR: dataDir }, stdio: ["ignore", "pipe", "inherit"] });
  await new Promise((r) => srv.stdout.once("data", r));
  fs.copyFileSync(layout, path.join(dataDir, ".objr-layout.json"));
  const userDir = fs.mkdtempSync(path.join(os.tmpdir(), "chromium-"));
  const browser = await chromium.launchPersistentContext(userDir, {
    executablePath: "/usr/bin/chromium", headless: true,
    viewport: { width: 1600, height: 1000 }, deviceScaleFactor: 1,
    args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
      "--disable-component-update", "--disable-sync", "--use-gl=angle", "--use-angle=swiftshader",
      "--enable-unsafe-swiftshader", "--ignore-gpu-blocklist"],
  });
  const page = browser.pages()[0] ?? (await browser.newPage());
  const logs = [];
  page.on("console", (m) => logs.push(`[${m.type()}] ${m.text()}`));
  page.on("pageerror", (e) => logs.push(`[pageerror] ${e.stack || e}`));
  const base = `http://127.0.0.1:${port}`;
  const q = new URLSearchParams({ ds: "remote-file", "ds.url": `${base}/data/${path.basename(mcap)}`,
    layout: "/data/.objr-layout.json" });
  if (seek !== "") q.set("time", new Date(Number(seek) * 1000).toISOString());
  const url = `${base}/?${q}`;
  console.log("opening", url);
  await page.goto(url, { waitUntil: "load" });
  // give it time to load the file, seek, and render the panels
  await page.waitForTimeout(Number(process.env.WAIT_MS || 25000));
  // dismiss the one-time "Open settings to configure topics and layers." hint if present
  try {
    const hint = page.getByText("Open settings to configure topics and layers.");
    if (await hint.count()) await hint.locator("xpath=..").locator("button").first().click({ timeout: 3000 });
  } catch (e) { logs.push(`[shot.js] could not dismiss hint: ${e.message.split("\n")[0]}`); }
  if (process.env.PROBLEMS === "1") {
    // show the data-source "Problems" tab (lists per-topic decode / schema errors, if any)
    try { await page.getByRole("tab", { name: "Problems" }).click({ timeout: 3000 }); }
    catch (e) { logs.push(`[shot.js] could not open Problems tab: ${e.message.split("\n")[0]}`); }
  }
  await page.waitForTimeout(1500);
  await page.screenshot({ path: out });
  fs.writeFileSync(out.replace(/\.png$/, "") + ".console.log", logs.join("\n") + "\n");
  console.log("wrote", out, `(${logs.length} console lines)`);
  await browser.close();
  srv.kill();
  fs.rmSync(userDir, { recursive: true, force: true });
})().catch((e) => { console.error(e); process.exit(1); });
