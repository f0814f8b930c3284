// Copyright (c) 2026 The Isometric_shape_interpolation authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Numbers the figures of a page, as CGAL's manual does: \cgalFigureBegin{name,...} puts an anchor
// `fig__name` and a caption that starts with a link to it; \cgalFigureRef{name} links to it. Both
// links read "Figure" without this script, "Figure N" with it (N in the order of the page).
(function() {
  var anchors = document.querySelectorAll('[id^="fig__"]');
  var number = {};
  for (var i = 0; i < anchors.length; ++i)
    if (!(anchors[i].id in number)) number[anchors[i].id] = Object.keys(number).length + 1;
  var links = document.querySelectorAll('a[href*="#fig__"]');
  for (var j = 0; j < links.length; ++j) {
    var target = links[j].getAttribute('href').split('#')[1];
    if (target in number) links[j].textContent = 'Figure ' + number[target];
  }
})();

// Concept pages, as in CGAL's manual: \cgalConcept marks a page with the element CGALConcept.
// A concept is documented as a class so that its types and functions get entries, but it is no
// class and has no header to include: the title says "Concept", and the #include line goes.
(function() {
  if (!document.getElementById('CGALConcept')) return;
  var titles = document.querySelectorAll('.headertitle .title');
  for (var i = 0; i < titles.length; ++i)
    if (titles[i].firstChild && titles[i].firstChild.nodeType === 3)
      titles[i].firstChild.nodeValue = titles[i].firstChild.nodeValue.replace('Class Reference', 'Concept Reference');
  var codes = document.querySelectorAll('.contents > p > code');
  for (var j = 0; j < codes.length; ++j)
    if (/^#include .*\/Concepts\//.test(codes[j].textContent)) codes[j].parentNode.style.display = 'none';
})();
