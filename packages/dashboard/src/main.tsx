import { createRoot } from 'react-dom/client';
import { App } from './App.js';
import { StoreContext } from './react/use-store.js';
import { connect } from './store/connection.js';
import { Store } from './store/store.js';
import './styles.css';

const store = new Store();
connect(store);
createRoot(document.getElementById('root') as HTMLElement).render(
  <StoreContext.Provider value={store}>
    <App />
  </StoreContext.Provider>,
);
