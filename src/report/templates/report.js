/* monologue report: episode filters and the silent-event toggle.
   Plain script (no modules, no network); the pages work without it. */
(function () {
  "use strict";
  var KEYS = ["outcome", "reason", "task", "variant"];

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
      if (KEYS.indexOf(key) >= 0) wanted[key] = value;
    });
    return wanted;
  }

  function writeHash(values) {
    var parts = [];
    KEYS.forEach(function (key) {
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
    var rows = Array.prototype.slice.call(table.querySelectorAll("tr.episode"));
    var set = function (id, n) {
      var el = document.getElementById(id);
      if (el) el.textContent = String(n);
    };

    function values() {
      var out = {};
      KEYS.forEach(function (key) { out[key] = selects[key] ? selects[key].value : ""; });
      return out;
    }

    function apply() {
      var want = values(), shown = 0, successes = 0, failures = 0, errors = 0;
      rows.forEach(function (row) {
        var ok = KEYS.every(function (key) {
          return !want[key] || row.getAttribute("data-" + key) === want[key];
        });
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
    apply();

    Object.keys(selects).forEach(function (key) {
      selects[key].addEventListener("change", function () { writeHash(apply()); });
    });
    window.addEventListener("hashchange", function () {
      var wanted = readHash();
      KEYS.forEach(function (key) { if (selects[key]) selects[key].value = wanted[key] || ""; });
      apply();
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
    if (table) setupFilters(table);
    var toggle = document.getElementById("toggle-silent");
    if (toggle) setupSilentToggle(toggle);
  });
})();
