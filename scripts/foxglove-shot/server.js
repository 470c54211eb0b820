// Minimal static server with HTTP Range support (needed by Foxglove Studio's remote-file source).
// usage: node server.js PORT  -- serves ./www, node_modules/@foxglove/studio-base/assets as /assets,
// react UMD builds as /vendor, and any file under $DATA_DIR (set by shot.js) as /data/<name>.
const http = require("http"), fs = require("fs"), path = require("path");
const port = Number(process.argv[2] || 8765);
const roots = [
  ["/assets/", path.join(__dirname, "node_modules/@foxglove/studio-base/assets")],
  ["/vendor/react/", path.join(__dirname, "node_modules/react/umd")],
  ["/vendor/react-dom/", path.join(__dirname, "node_modules/react-dom/umd")],
  ["/data/", process.env.DATA_DIR || process.cwd()],
  ["/", path.join(__dirname, "www")],
];
const types = { ".html": "text/html", ".js": "text/javascript", ".wasm": "application/wasm", ".png": "image/png",
  ".ttf": "font/ttf", ".json": "application/json", ".mcap": "application/octet-stream", ".css": "text/css" };
http.createServer((req, res) => {
  const url = decodeURIComponent(new URL(req.url, "http://x").pathname);
  let file;
  for (const [pre, dir] of roots) if (url.startsWith(pre)) {
    file = path.join(dir, url.slice(pre.length) || "index.html");
    if (!file.startsWith(dir)) file = undefined;
    break;
  }
  let st;
  try { st = fs.statSync(file); } catch { res.writeHead(404); res.end("not found"); return; }
  if (st.isDirectory()) { file = path.join(file, "index.html"); st = fs.statSync(file); }
  const hdr = { "Content-Type": types[path.extname(file)] || "application/octet-stream", "Accept-Ranges": "bytes",
    "Access-Control-Allow-Origin": "*", "Access-Control-Expose-Headers": "Accept-Ranges, Content-Length, Content-Range",
    "Cache-Control": "no-store", "Last-Modified": st.mtime.toUTCString() };
  const m = /^bytes=(\d*)-(\d*)$/.exec(req.headers.range || "");
  if (m) {
    let start = m[1] === "" ? st.size - Number(m[2]) : Number(m[1]);
    let end = m[1] !== "" && m[2] !== "" ? Math.min(Number(m[2]), st.size - 1) : st.size - 1;
    if (start > end || start >= st.size) { res.writeHead(416, { "Content-Range": `bytes */${st.size}` }); res.end(); return; }
    res.writeHead(206, { ...hdr, "Content-Length": end - start + 1, "Content-Range": `bytes ${start}-${end}/${st.size}` });
    if (req.method === "HEAD") { res.end(); return; }
    fs.createReadStream(file, { start, end }).pipe(res);
  } else {
    res.writeHead(200, { ...hdr, "Content-Length": st.size });
    if (req.method === "HEAD") { res.end(); return; }
    fs.createReadStream(file).pipe(res);
  }
}).listen(port, "127.0.0.1", () => console.log(`serving on http://127.0.0.1:${port}/`));
