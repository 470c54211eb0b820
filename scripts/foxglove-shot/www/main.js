// Boots the studio-base App with in-memory layout storage and a preselected layout.
// Layout JSON is fetched from ?layout=<url> (default /layout.json); data source comes from the
// standard deep link params, e.g. ?ds=remote-file&ds.url=http://127.0.0.1:8765/data/trial.mcap
(async () => {
  const S = window; // UMD exports were assigned onto `self`
  const params = new URLSearchParams(location.search);
  const layoutUrl = params.get("layout") || "/layout.json";
  const layoutData = await (await fetch(layoutUrl, { cache: "no-store" })).json();
  const LAYOUT_ID = "objr-layout";
  const now = new Date().toISOString();
  const layouts = new Map([["local", new Map([[LAYOUT_ID, {
    id: LAYOUT_ID, name: "objr", permission: "CREATOR_WRITE",
    baseline: { data: layoutData, savedAt: now }, working: undefined, syncInfo: undefined,
  }]])]]);
  const layoutStorage = {
    async list(ns) { return Array.from(layouts.get(ns)?.values() ?? []); },
    async get(ns, id) { return layouts.get(ns)?.get(id); },
    async put(ns, layout) { if (!layouts.has(ns)) layouts.set(ns, new Map()); layouts.get(ns).set(layout.id, layout); return layout; },
    async delete(ns, id) { layouts.get(ns)?.delete(id); },
    async importLayouts() {},
    async migrateUnnamespacedLayouts() {},
  };
  localStorage.setItem("studio.profile-data", JSON.stringify({ currentLayoutId: LAYOUT_ID,
    onboarding: { settingsTooltipShownForPanelTypes: ["3D", "ImageViewPanel", "Plot", "RawMessages"] } }));
  const values = new Map(), listeners = new Map();
  const appConfiguration = {
    get: (k) => values.get(k),
    set: async (k, v) => { values.set(k, v); for (const cb of listeners.get(k) ?? []) cb(v); },
    addChangeListener: (k, cb) => { if (!listeners.has(k)) listeners.set(k, new Set()); listeners.get(k).add(cb); },
    removeChangeListener: (k, cb) => listeners.get(k)?.delete(cb),
  };
  S.overwriteFetch();
  await S.waitForFonts();
  await S.initI18n();
  const dataSources = [
    new S.McapLocalDataSourceFactory(),
    new S.RemoteDataSourceFactory(),
    new S.FoxgloveWebSocketDataSourceFactory(),
  ];
  const extensionLoaders = [new S.IdbExtensionLoader("local")];
  const el = React.createElement(S.App, {
    deepLinks: [location.href], dataSources, appConfiguration, layoutStorage, extensionLoaders,
    enableGlobalCss: true, enableLaunchPreferenceScreen: false,
  });
  ReactDOM.render(el, document.getElementById("root"));
})().catch((e) => { console.error("BOOT FAILED", e); document.body.insertAdjacentText("afterbegin", "BOOT FAILED: " + e); });
