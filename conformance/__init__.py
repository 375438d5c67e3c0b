"""meca-conformance: protocol conformance suite for the Mecademic TCP/Text API."""

__version__ = "0.1.0"
