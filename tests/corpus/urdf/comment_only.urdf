<?xml version="1.0"?>
<!-- Nothing but a comment: no <robot> element. -->
