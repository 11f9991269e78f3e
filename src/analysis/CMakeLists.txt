# src/analysis: see STYLE.md for its place in the layering
