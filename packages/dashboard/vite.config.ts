import react from '@vitejs/plugin-react';
import { defineConfig } from 'vite';

// Built into the server package (packages/server/dashboard/, published with it), served at /. The dev server proxies /ws and /api to a
// running frc-dashboard on 5800.
export default defineConfig({
  plugins: [react()],
  base: './',
  build: { outDir: '../server/dashboard', emptyOutDir: true, chunkSizeWarningLimit: 1024 },
  server: {
    proxy: { '/ws': { target: 'ws://127.0.0.1:5800', ws: true }, '/api': 'http://127.0.0.1:5800' },
  },
});
