# ui: the crawlerlab executable (CLI commands and the ImGui lab).
