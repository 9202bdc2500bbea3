# tests for src/model
# --- core model tests (lead) ---
# --- end core block ---
# --- paper work tests (edit only this block) ---
# --- end paper block ---
# --- consistent-model tests (edit only this block) ---
# --- end consistent block ---
