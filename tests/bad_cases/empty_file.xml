<?xml version="1.0"?>
<!-- An XML case file with no root element at all. -->
<!-- expect: empty_file.xml:3:22: error: XML syntax error: No document element found -->
