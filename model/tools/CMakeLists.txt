# tools: added below
