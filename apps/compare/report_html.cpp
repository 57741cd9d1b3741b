#include "apps/compare/report_html.h"

#include "apps/compare/report_html_text.h"
#include "apps/compare/studies.h"

namespace shadowlab::compare {

namespace {

constexpr const char* kStyle = R"css(
body { font-family: sans-serif; font-size: 14px; margin: 1.5em; color: #1a1a1a; background: #fff; }
h1 { font-size: 1.6em; } h2 { margin-top: 2em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; margin: 0.5em 0 1em; }
th, td { border: 1px solid #d0d0d0; padding: 3px 6px; vertical-align: top; text-align: left; }
th { background: #f0f0f0; }
td.num { text-align: right; white-space: nowrap; font-variant-numeric: tabular-nums; }
td.error, span.incomplete { color: #a00000; }
td.counters, span.note, span.range { font-size: 0.85em; color: #555; }
td.label { max-width: 22em; }
table.header th { width: 9em; }
.banner { padding: 0.6em 1em; font-weight: bold; border-radius: 4px; }
.incomplete { background: #fff0c0; border: 2px solid #d09000; }
.front { font-size: 0.75em; background: #e0f0e0; border: 1px solid #60a060; padding: 0 3px; }
.scroll { overflow-x: auto; }
figure { margin: 0; }
figure.plot { margin: 0.5em 0 1em; }
figure.plot img { max-width: 100%; height: auto; border: 1px solid #e0e0e0; }
figure.thumb { display: inline-block; margin: 0 4px 4px 0; }
figure.thumb img { width: 200px; height: auto; display: block; cursor: zoom-in; }
figure.inset img { image-rendering: pixelated; }
figure.vis img { background: #2b2b2b; padding: 4px; border: 1px solid #2b2b2b; }
figcaption { font-size: 0.8em; color: #555; max-width: 200px; }
td.counters details summary { cursor: pointer; white-space: nowrap; }
td.counters details { max-width: 28em; }
.metric-plots select { font-size: 1em; margin: 0.3em 0; }
#lightbox { position: fixed; inset: 0; background: rgba(20, 20, 20, 0.92); display: none;
            align-items: center; justify-content: center; flex-direction: column; z-index: 10;
            cursor: zoom-out; }
#lightbox.open { display: flex; }
#lightbox img { max-width: 95vw; max-height: 90vh; min-width: 60vw; object-fit: contain;
                image-rendering: pixelated; background: #2b2b2b; }
#lightbox p { color: #eee; margin: 0.4em; }
p.bad-input { color: #a00000; font-weight: bold; }
figure.plot figcaption, figure.video figcaption { max-width: none; }
figure.video { margin: 0.5em 0 1em; }
figure.video video { max-width: 100%; height: auto; border: 1px solid #e0e0e0; }
.missing { width: 200px; padding: 1em 0; text-align: center; background: #f6f6f6;
           color: #a00000; font-size: 0.8em; word-break: break-all; }
p.empty { color: #666; font-style: italic; }
nav a { margin-right: 0.8em; }
)css";

// Counts the page's images once everything has loaded, and its videos as each one has a
// decoded frame and as it plays; the browser test reads the result.
constexpr const char* kScript = R"js(
window.addEventListener('load', function () {
  var images = document.images, loaded = 0;
  for (var i = 0; i < images.length; ++i) {
    if (images[i].complete && images[i].naturalWidth > 0) ++loaded;
  }
  document.body.setAttribute('data-images-total', String(images.length));
  document.body.setAttribute('data-images-loaded', String(loaded));
});
/* The metric selector of each view's error-time plots: one figure shown at a time. An address
   ending in #metric=NAME selects NAME in every view; an unknown NAME is said in one sentence. */
(function () {
  var groups = document.querySelectorAll('.metric-plots');
  function show(group, name) {
    var figures = group.querySelectorAll('figure.error-time'), found = false;
    for (var i = 0; i < figures.length; ++i) {
      var match = figures[i].getAttribute('data-metric') === name;
      figures[i].hidden = !match;
      found = found || match;
    }
    if (found) group.querySelector('select').value = name;
    return found;
  }
  for (var g = 0; g < groups.length; ++g) {
    (function (group) {
      group.querySelector('select').addEventListener('change', function (e) {
        show(group, e.target.value);
      });
    })(groups[g]);
  }
  var m = /(?:^#|&)metric=([^&]*)/.exec(location.hash);
  if (m && groups.length) {
    var name = decodeURIComponent(m[1]), known = false;
    for (var g2 = 0; g2 < groups.length; ++g2) known = show(groups[g2], name) || known;
    if (!known) {
      var note = document.createElement('p');
      note.className = 'bad-input';
      note.id = 'bad-metric';
      var options = groups[0].querySelectorAll('option'), names = [];
      for (var o = 0; o < options.length; ++o) names.push(options[o].value);
      note.textContent = 'Unknown metric \'' + name + '\' in the address (known: ' +
          names.join(', ') + ').';
      document.body.insertBefore(note, document.body.firstChild);
    }
  }
})();
/* Click to enlarge: a thumbnail or plot opens in an overlay (the link still works without
   script); a click or Escape closes it. */
(function () {
  /* Made at the first click: an empty <img> would count as an image that did not load. */
  var box = null, img = null, caption = null;
  function close() { if (box) box.classList.remove('open'); }
  function make() {
    box = document.createElement('div');
    img = document.createElement('img');
    caption = document.createElement('p');
    box.id = 'lightbox';
    box.appendChild(img);
    box.appendChild(caption);
    document.body.appendChild(box);
    box.addEventListener('click', close);
  }
  document.addEventListener('keydown', function (e) { if (e.key === 'Escape') close(); });
  var links = document.querySelectorAll('figure.thumb a, figure.plot a');
  for (var i = 0; i < links.length; ++i) {
    links[i].addEventListener('click', function (e) {
      e.preventDefault();
      if (!box) make();
      var thumb = this.querySelector('img');
      img.src = this.getAttribute('href');
      img.alt = thumb ? thumb.alt : '';
      caption.textContent = img.alt;
      box.classList.add('open');
    });
  }
})();
(function () {
  var videos = document.getElementsByTagName('video'), loaded = 0, played = 0;
  document.body.setAttribute('data-videos-total', String(videos.length));
  function count(name, n) { document.body.setAttribute(name, String(n)); }
  count('data-videos-loaded', 0);
  count('data-videos-played', 0);
  for (var i = 0; i < videos.length; ++i) {
    (function (v) {
      var sawData = false, sawPlay = false;
      /* Browsers pause a muted autoplay video while it is off screen; these start anyway. */
      function onData() {
        if (sawData) return;
        sawData = true;
        count('data-videos-loaded', ++loaded);
        var p = v.play();
        if (p && p.catch) p.catch(function () {});
      }
      if (v.readyState >= 2) onData();
      v.addEventListener('loadeddata', onData);
      v.addEventListener('timeupdate', function () {
        if (!sawPlay && v.currentTime > 0) { sawPlay = true; count('data-videos-played', ++played); }
      });
    })(videos[i]);
  }
})();
)js";

std::string headerRow(const std::string& name, const std::string& value) {
    return "<tr><th>" + htmlEscape(name) + "</th><td>" + htmlEscape(value) + "</td></tr>\n";
}

bool isComplete(const Json& results) {
    const Json* complete = findAt(results, {"complete"});
    return complete && complete->is_boolean() && complete->get<bool>();
}

std::string headerHtml(const ReportIndex& index) {
    const Json& results = *index.results;
    const auto count = [&](const char* key) {
        const std::string text = textAt(results, {key});
        return text.empty() ? std::string("?") : text;
    };
    const std::string done = count("done");
    const std::string total = count("total");
    const std::string failed = count("failed");
    std::string html;
    if (!isComplete(results)) {
        html += "<p class=\"banner incomplete\" id=\"incomplete\">INCOMPLETE: " + htmlEscape(done) +
                " of " + htmlEscape(total) +
                " runs are measured. This report is partial; resuming the run completes it.</p>\n";
    }
    html += "<table class=\"header\">\n";
    for (const char* key : {"device", "driver", "build", "date", "command", "sweep", "sweep_hash",
                            "frames", "warmup", "truth_rays", "shard"}) {
        const Json* value = findAt(results, {"header", key});
        if (value || std::string_view(key) != "shard") {
            html += headerRow(key, value ? jsonText(*value) : "");
        }
    }
    html += headerRow("runs", done + " done of " + total + ", " + failed + " failed");
    return html + "</table>\n";
}

std::string failedHtml(const ReportIndex& index) {
    std::string rows;
    for (const Json* run : index.runs) {
        if (!runFailed(*run)) continue;
        const std::string viewId = textAt(*run, {"view"});
        const Json* view = index.view(viewId);
        const std::string viewCell = view ? "<a href=\"#" + htmlEscape(viewAnchor(*view)) + "\">" +
                                                htmlEscape(viewId) + "</a>"
                                          : htmlEscape(viewId);
        rows += "<tr><td>" + htmlEscape(textAt(*run, {"label"})) + "</td><td>" + viewCell +
                "</td><td class=\"error\">" + htmlEscape(textAt(*run, {"error"})) + "</td></tr>\n";
    }
    if (rows.empty()) return "";
    return "<section id=\"failed\">\n<h2>Failed runs</h2>\n<table class=\"failed\">\n<thead><tr>"
           "<th>run</th><th>view</th><th>error</th></tr></thead>\n<tbody>\n" +
           rows + "</tbody></table>\n</section>\n";
}

std::string navHtml(const ReportIndex& index, bool anyFailed, bool scaling, bool duality,
                    bool costModel) {
    std::string html = "<nav>";
    if (anyFailed) html += "<a href=\"#failed\">failed runs</a>";
    for (const Json* view : index.views) {
        html += "<a href=\"#" + htmlEscape(viewAnchor(*view)) + "\">" +
                htmlEscape(textAt(*view, {"id"}) + " " + textAt(*view, {"scene"}) + " " +
                           textAt(*view, {"width"}) + "x" + textAt(*view, {"height"})) +
                "</a>";
    }
    if (scaling) html += "<a href=\"#scaling\">scaling</a>";
    if (duality) html += "<a href=\"#duality\">duality</a>";
    if (costModel) html += "<a href=\"#cost-model\">cost model</a>";
    return html + "</nav>\n";
}

std::string plotsSection(const std::vector<ReportPlot>& plots, PlotKind kind, const char* id,
                         const char* title, const char* intro) {
    std::string figures;
    for (const ReportPlot& p : plots) {
        if (p.kind == kind) figures += plotFigure(p);
    }
    if (figures.empty()) return "";
    return "<section id=\"" + std::string(id) + "\">\n<h2>" + title + "</h2>\n<p>" + intro +
           "</p>\n" + figures + "</section>\n";
}

bool hasKind(const std::vector<ReportPlot>& plots, PlotKind kind) {
    for (const ReportPlot& p : plots) {
        if (p.kind == kind) return true;
    }
    return false;
}

}  // namespace

std::string reportHtml(const ReportIndex& index, const std::vector<ReportPlot>& plots,
                       const std::filesystem::path& directory) {
    const std::string device = textAt(*index.results, {"header", "device"});
    const std::string failed = failedHtml(index);
    const std::string costModel = costModelSectionHtml(index, plots);
    std::string html = "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n";
    html += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n";
    html += "<title>" + htmlEscape("shadowlab comparison" + (device.empty() ? "" : ": " + device)) +
            "</title>\n<style>" + kStyle + "</style>\n</head>\n<body>\n";
    html += "<h1>Hard-shadow comparison</h1>\n";
    html += headerHtml(index);
    html += navHtml(index, !failed.empty(), hasKind(plots, PlotKind::Scaling),
                    hasKind(plots, PlotKind::Duality), !costModel.empty());
    html += failed;
    for (const Json* view : index.views) html += viewSectionHtml(index, *view, plots, directory);
    if (index.views.empty()) html += "<p class=\"empty\">The document has no views.</p>\n";
    html += plotsSection(plots, PlotKind::Scaling, "scaling", "Scaling",
                         "Technique time as the scene, the image or a swept parameter grows; "
                         "each line joins runs that differ only in that quantity.");
    html += plotsSection(plots, PlotKind::Duality, "duality",
                         "Duality: IZB list length and "
                         "shadow-map texel density",
                         "The irregular z-buffer's mean list length per pixel against the "
                         "shadow map's texel density at the same pixels, in density bins; where "
                         "both count the same thing the points follow the dashed y = x.");
    html += costModel;
    // A study's CSV is always written (report.cpp) but named only when it has rows.
    std::string studyLinks;
    for (const Study& study : studies(index)) {
        const std::string file = htmlEscape(study.decl.name) + ".csv";
        if (!study.groups.empty()) studyLinks += "<a href=\"" + file + "\">" + file + "</a>, ";
    }
    // The paper figures (paper_figures.h), when they are in their default folder.
    std::error_code ec;
    const std::string figures =
        std::filesystem::is_regular_file(directory / "figures" / "index.html", ec)
            ? "Paper figures (SVG, PDF, data, captions): <a "
              "href=\"figures/index.html\">figures/</a>. "
            : "";
    html += "<footer><p>" + figures + "Data: <a href=\"results.csv\">results.csv</a>, " +
            studyLinks +
            "<a href=\"results.json\">results.json</a>, <a href=\"metrics.json\">metrics.json</a> "
            "(what each metric column means); plot scripts and data in "
            "<a href=\"plots/\">plots/</a>.</p></footer>\n";
    html += std::string("<script>") + kScript + "</script>\n</body>\n</html>\n";
    return html;
}

}  // namespace shadowlab::compare
