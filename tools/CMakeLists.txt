# tools: filled in by later steps
