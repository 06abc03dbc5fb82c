"""The coil database: every wind, report and yield run, one row each, for traceability and SPC.

SQLAlchemy Core (:mod:`.schema`) on SQLite (the embedded default, one file) or PostgreSQL
(a factory's shared server, ``postgresql://...``), its schema migrated by Alembic (the scripts
in ``migrations/``, shipped in the package; :mod:`.store` creates or upgrades a database on
first use and refuses one newer than the code). :mod:`.location` finds which database a
command uses, :mod:`.records` turns a run folder into a row, :mod:`.recording` records a run
without ever breaking it (an unreachable database warns once; the run folder stays the source
of truth and ``fogwind coils import`` recovers it), :mod:`.query` lists, shows and exports,
:mod:`.spc` draws the individuals / moving-range control chart per machine.
"""
