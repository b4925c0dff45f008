<?xml version="1.0" encoding="UTF-8"?>
<!-- The page, script and style, compiled into rice-dashboard: nothing is
     read from disk or fetched from elsewhere when the page is served. -->
<gresources>
  <gresource prefix="/org/rice/dashboard">
    <file>index.html</file>
    <file>app.js</file>
    <file>style.css</file>
  </gresource>
</gresources>
