import { defineConfig } from 'vite';
import react from '@vitejs/plugin-react';

// The editor is served by `skillflow serve` from `dist/` (built by the root `prepare` script during
// `npm ci`). `npm run dev -w @skillflow/editor` serves it with hot reload and forwards the API to a
// server started separately on the default port.
const api = process.env['SKILLFLOW_API'] ?? 'http://127.0.0.1:8740';

export default defineConfig({
  plugins: [react()],
  base: '/',
  build: {
    outDir: 'dist',
    emptyOutDir: true,
    // elkjs alone is ~1.5 MB; it is loaded on demand (layout), so the first paint does not wait for it.
    chunkSizeWarningLimit: 2000,
  },
  // The validation worker imports core like the page does; ES module workers keep one module graph.
  worker: { format: 'es' },
  server: {
    proxy: {
      '/api': { target: api, ws: true, changeOrigin: true },
    },
  },
});
