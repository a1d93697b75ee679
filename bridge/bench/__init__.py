"""``posebridge bench NAME``: what the product's parts cost, measured (never asserted in tests).

One module per bench, each with ``main(argv) -> int``: ``solver``, ``inference``, ``outputs``,
``recording`` (``bench vrma``), ``pipeline``, ``batch``. They import the product; the product never
imports them (only ``posebridge.cli`` runs them, tests/test_imports.py checks it).
"""
