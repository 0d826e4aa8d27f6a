# properties: filled in by later steps
