// The page is built into the build folder (MNEMO_WEB_OUT, set by web/CMakeLists.txt), never into the
// sources; relative asset paths so the server may serve it from any prefix.
import { defineConfig } from 'vite';

export default defineConfig({
  base: './',
  build: {
    outDir: process.env.MNEMO_WEB_OUT || 'dist',
    emptyOutDir: true,
    chunkSizeWarningLimit: 2000,
  },
});
