-- pandoc filter for `make report-html`: links between report pages (NAME.md) point at the
-- HTML pages (NAME.html; README.md is the site's index.html).
function Link(el)
  if el.target:match("^README%.md") then
    el.target = el.target:gsub("^README%.md", "index.html")
  elseif not el.target:match("^%a+://") then
    el.target = el.target:gsub("%.md$", ".html"):gsub("%.md#", ".html#")
  end
  return el
end
