/* monologue report: the episode list's search, filters and sorting, and
   the silent-event toggle. Plain script (no modules, no network); the
   pages work without it. */
(function () {
  "use strict";
  var KEYS = ["outcome", "reason", "task", "variant"];
  // `q` (the search box) travels in the URL with the filters.
  var HASH_KEYS = KEYS.concat(["q"]);

  function readHash() {
    var wanted = {};
    var hash = (window.location && window.location.hash) || "";
    hash.replace(/^#/, "").split("&").forEach(function (pair) {
      if (!pair) return;
      var at = pair.indexOf("=");
      var key = at < 0 ? pair : pair.slice(0, at);
      var value = at < 0 ? "" : pair.slice(at + 1);
      // A fragment is percent-encoded, not form-encoded: `+` is a plus.
      try {
        key = decodeURIComponent(key);
        value = decodeURIComponent(value);
      } catch (e) { return; }
      if (HASH_KEYS.indexOf(key) >= 0) wanted[key] = value;
    });
    return wanted;
  }

  function writeHash(values) {
    var parts = [];
    HASH_KEYS.forEach(function (key) {
      if (values[key]) parts.push(key + "=" + encodeURIComponent(values[key]));
    });
    var url = window.location.pathname + window.location.search + (parts.length ? "#" + parts.join("&") : "");
    try { window.history.replaceState(null, "", url); } catch (e) { /* file:// may refuse */ }
  }

  function setupFilters(table) {
    var selects = {};
    KEYS.forEach(function (key) {
      var select = document.getElementById("filter-" + key);
      if (select) selects[key] = select;
    });
    var search = document.getElementById("search");
    var rows = Array.prototype.slice.call(table.querySelectorAll("tr.episode"));
    // What the search box looks in: the row's text, once.
    var haystack = rows.map(function (row) {
      return (row.textContent || "").replace(/\s+/g, " ").toLowerCase();
    });
    var set = function (id, n) {
      var el = document.getElementById(id);
      if (el) el.textContent = String(n);
    };

    function values() {
      var out = {};
      KEYS.forEach(function (key) { out[key] = selects[key] ? selects[key].value : ""; });
      out.q = search ? search.value : "";
      return out;
    }

    function apply() {
      var want = values(), shown = 0, successes = 0, failures = 0, errors = 0;
      // Every word of the search must be somewhere in the row.
      var words = want.q.toLowerCase().split(/\s+/).filter(function (w) { return w; });
      rows.forEach(function (row, i) {
        var ok = KEYS.every(function (key) {
          return !want[key] || row.getAttribute("data-" + key) === want[key];
        }) && words.every(function (w) { return haystack[i].indexOf(w) >= 0; });
        row.hidden = !ok;
        if (!ok) return;
        shown += 1;
        var outcome = row.getAttribute("data-outcome");
        if (outcome === "success") successes += 1;
        else if (outcome === "failure") failures += 1;
        else if (outcome === "error") errors += 1;
      });
      set("shown-count", shown);
      set("total-count", rows.length);
      set("shown-successes", successes);
      set("shown-failures", failures);
      set("shown-errors", errors);
      return want;
    }

    var initial = readHash();
    KEYS.forEach(function (key) {
      var select = selects[key], value = initial[key];
      if (!select || value === undefined) return;
      var known = Array.prototype.some.call(select.options, function (o) { return o.value === value; });
      if (!known) {
        // keep a value from the link even if this run has no such episode
        var option = document.createElement("option");
        option.value = value;
        option.textContent = value;
        select.appendChild(option);
      }
      select.value = value;
    });
    if (search && initial.q !== undefined) search.value = initial.q;
    apply();

    Object.keys(selects).forEach(function (key) {
      selects[key].addEventListener("change", function () { writeHash(apply()); });
    });
    if (search) search.addEventListener("input", function () { writeHash(apply()); });
    // Enter in the search box does not submit (reload) the page.
    var form = document.getElementById("filters");
    if (form) form.addEventListener("submit", function (e) { e.preventDefault(); });
    window.addEventListener("hashchange", function () {
      var wanted = readHash();
      KEYS.forEach(function (key) { if (selects[key]) selects[key].value = wanted[key] || ""; });
      if (search) search.value = wanted.q || "";
      apply();
    });
  }

  /* A click on a header sorts the rows by that column, again the other
     way; numbers as numbers, text as text, ties in the order they came. */
  function setupSort(table) {
    var body = table.tBodies[0];
    var heads = Array.prototype.slice.call(table.querySelectorAll("thead th.sortable"));
    if (!body || !heads.length) return;
    var rows = Array.prototype.slice.call(body.rows);
    rows.forEach(function (row, i) { row.setAttribute("data-order", String(i)); });

    function key(row, column, numeric) {
      var cell = row.cells[column];
      if (!cell) return numeric ? -Infinity : "";
      var raw = cell.getAttribute("data-sort");
      if (raw === null) raw = (cell.textContent || "").trim();
      if (!numeric) return raw.toLowerCase();
      var n = parseFloat(raw);
      return isNaN(n) ? -Infinity : n;
    }

    heads.forEach(function (th) {
      th.addEventListener("click", function () {
        var column = th.cellIndex;
        var numeric = th.getAttribute("data-type") === "num";
        var dir = th.getAttribute("aria-sort") === "ascending" ? -1 : 1;
        heads.forEach(function (h) { h.setAttribute("aria-sort", "none"); });
        th.setAttribute("aria-sort", dir > 0 ? "ascending" : "descending");
        var keyed = Array.prototype.slice.call(body.rows).map(function (row) {
          return { row: row, key: key(row, column, numeric), order: +row.getAttribute("data-order") };
        });
        keyed.sort(function (a, b) {
          if (a.key < b.key) return -dir;
          if (a.key > b.key) return dir;
          return a.order - b.order;
        });
        keyed.forEach(function (k) { body.appendChild(k.row); });
      });
    });
  }

  function setupSilentToggle(button) {
    var body = document.body;
    var label = function () {
      var hidden = body.classList.contains("hide-silent");
      button.textContent = hidden ? "show silent events" : "hide silent events";
      button.setAttribute("aria-pressed", hidden ? "false" : "true");
    };
    button.addEventListener("click", function () {
      body.classList.toggle("hide-silent");
      label();
    });
    label();
  }

  document.addEventListener("DOMContentLoaded", function () {
    var table = document.getElementById("episodes");
    if (table) {
      setupFilters(table);
      setupSort(table);
    }
    var toggle = document.getElementById("toggle-silent");
    if (toggle) setupSilentToggle(toggle);
  });
})();
