"""``fogwind serve``: one process that owns the machine (the twin) and serves it.

- :mod:`.machine`: the machine service: the one thread that drives the machine, the job
  queue, manual commands, the emergency stop, real-time pacing, the status it publishes;
- :mod:`.jobs`: uploaded programs and their checks; :mod:`.runs`: past run folders and the
  ones a kill left to resume;
- :mod:`.status`, :mod:`.history`: the status object and its changes, the signal history;
- :mod:`.auth`: roles, tokens, the login link, the Origin check;
- :mod:`.rpc`, :mod:`.methods`: JSON-RPC 2.0 framing and the method table;
- :mod:`.app`: the HTTP server (the console at ``/``, ``/websocket``, ``/jsonrpc``);
- ``static/``: the browser console (Chart.js vendored, no network at run time).

A program runs through :mod:`fogwind.program.run` exactly as ``fogwind wind`` runs it.
"""
