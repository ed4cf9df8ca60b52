"""``hp67 web``: the HP-67 in the browser (a Flask app on loopback).

Every import from the rest of hp67 goes through :mod:`.bridge`.
"""
