<?xml version="1.0"?>
<!-- expect: empty_file.xml:3:74: error: XML syntax error: No document element found -->
<!-- An XML case file with no root element at all, only this comment. -->
