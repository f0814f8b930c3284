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
