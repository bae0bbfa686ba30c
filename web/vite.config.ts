import { defineConfig } from 'vite';

// Built by scripts/build-web.sh into ../static (served by `hdnf serve`). static/vendor/ holds the
// vendored Swagger UI, so the output directory is never emptied; the script removes the previous
// index.html and assets/ itself. File names carry content hashes only: the output is
// deterministic.
export default defineConfig({
  root: new URL('.', import.meta.url).pathname,
  base: '/',
  build: {
    outDir: '../static',
    emptyOutDir: false,
    assetsDir: 'assets',
    target: 'es2022',
    sourcemap: false,
    chunkSizeWarningLimit: 1500,
  },
  server: {
    // `npm run dev`: the API comes from a local `hdnf serve`.
    proxy: {
      '/api': 'http://127.0.0.1:8080',
      '/readyz': 'http://127.0.0.1:8080',
      '/healthz': 'http://127.0.0.1:8080',
    },
  },
});
