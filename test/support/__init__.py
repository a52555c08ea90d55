"""Helpers the tests share (no tests here): graph processes, recordings, the servo bus."""
